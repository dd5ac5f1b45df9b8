#include "petrel/cortex/hierarchy_manifest.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
#include <sstream>

#include "petrel/cortex/diagnostic.h"

namespace petrel::cortex {
namespace {

std::string Resolve(const std::string& base, const std::string& path) {
  if (path.empty() || path.front() == '/' || base.empty()) return path;
  return base.back() == '/' ? base + path : base + "/" + path;
}

// 1-based; a node without a place in the text (an empty document) is line 1.
int Line(const YAML::Mark& mark) {
  return mark.line < 0 ? 1 : mark.line + 1;
}
int Line(const YAML::Node& node) {
  return Line(node.Mark());
}

}  // namespace

HierarchyManifest ParseHierarchyManifest(std::string_view text, const std::string& file,
                                         const std::string& base_directory) {
  std::vector<Diagnostic> errors;
  HierarchyManifest out;
  out.source = file;
  YAML::Node doc;
  try {
    doc = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw LoadError({MakeError(file, Line(e.mark), "malformed YAML: " + e.msg,
                               "a YAML mapping with root and nets")});
  }
  if (!doc.IsMap()) {
    throw LoadError({MakeError(file, doc ? Line(doc) : 1, "the manifest is not a mapping",
                               "keys root, level, nets, files")});
  }
  const std::set<std::string> known = {"root", "level", "nets", "files"};
  for (const auto& entry : doc) {
    if (!entry.first.IsScalar()) {
      errors.push_back(MakeError(file, Line(entry.first), "a key is not a string",
                                 "root, level, nets or files"));
      continue;
    }
    const std::string key = entry.first.as<std::string>();
    if (known.count(key) == 0) {
      errors.push_back(MakeError(file, Line(entry.first), "unknown key '" + key + "'",
                                 "root, level, nets or files"));
    }
  }
  try {
    const YAML::Node root = doc["root"];
    if (!root || !root.IsScalar() || root.as<std::string>().empty()) {
      errors.push_back(MakeError(file, root ? Line(root) : 1, "no root net",
                                 "root: <name of the TeamOrganizer net>"));
    } else {
      out.root = root.as<std::string>();
    }
    if (const YAML::Node level = doc["level"]) {
      const std::optional<Level> parsed =
          level.IsScalar() ? ParseLevel(level.as<std::string>()) : std::nullopt;
      if (!parsed) {
        errors.push_back(MakeError(file, Line(level), "unknown level",
                                   "team_organizer, behavior_coordinator or behavior_executor"));
      } else {
        out.root_level = *parsed;
      }
    }
    const YAML::Node nets = doc["nets"];
    if (!nets) {
      out.net_directories.push_back(Resolve(base_directory, "."));
    } else if (nets.IsScalar()) {
      out.net_directories.push_back(Resolve(base_directory, nets.as<std::string>()));
    } else if (nets.IsSequence()) {
      for (const YAML::Node& dir : nets) {
        if (!dir.IsScalar()) {
          errors.push_back(MakeError(file, Line(dir), "a net directory is not a string",
                                     "a list of directories"));
          continue;
        }
        out.net_directories.push_back(Resolve(base_directory, dir.as<std::string>()));
      }
    } else {
      errors.push_back(MakeError(file, Line(nets), "nets is neither a directory nor a list",
                                 "nets: dir or nets: [dir, ...]"));
    }
    if (const YAML::Node files = doc["files"]) {
      if (!files.IsMap()) {
        errors.push_back(
            MakeError(file, Line(files), "files is not a mapping", "files: {NetName: path}"));
      } else {
        for (const auto& entry : files) {
          if (!entry.second.IsScalar()) {
            errors.push_back(
                MakeError(file, Line(entry.second), "a file is not a string", "NetName: path"));
            continue;
          }
          out.files[entry.first.as<std::string>()] =
              Resolve(base_directory, entry.second.as<std::string>());
        }
      }
    }
  } catch (const YAML::Exception& e) {
    errors.push_back(MakeError(file, Line(e.mark), "bad value: " + e.msg, "a string"));
  }
  if (!errors.empty()) throw LoadError(std::move(errors));
  return out;
}

HierarchyManifest ReadHierarchyManifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw LoadError({MakeError(path, 0, "cannot open file", "a readable manifest")});
  std::ostringstream text;
  text << in.rdbuf();
  const std::size_t slash = path.find_last_of('/');
  const std::string base = slash == std::string::npos ? std::string() : path.substr(0, slash);
  return ParseHierarchyManifest(text.str(), path, base);
}

}  // namespace petrel::cortex
