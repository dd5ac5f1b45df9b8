// mcap_write_sample FILE {zstd|lz4|none} [--crash]
// Writes the file check_with_mcap_core.sh hands to @mcap/core: two schemas,
// three channels (one without a schema), 100 messages in several chunks, some
// written after later ones (log times out of order). With --crash it stops
// after Flush() at the 60th message without closing, as a SIGKILL would.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "petrel/mcap/writer.h"

int main(int argc, char** argv) {
  using petrel::mcap::Compression;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s FILE {zstd|lz4|none} [--crash]\n", argv[0]);
    return 2;
  }
  const std::string name = argv[2];
  petrel::mcap::WriterOptions options;
  options.compression = name == "zstd"  ? Compression::kZstd
                        : name == "lz4" ? Compression::kLz4
                                        : Compression::kNone;
  options.chunk_bytes = 2048;
  const bool crash = argc > 3 && std::strcmp(argv[3], "--crash") == 0;
  auto writer = petrel::mcap::Writer::Open(argv[1], options);
  const auto pose = writer->AddSchema("petrel/Pose", "jsonschema", R"({"type":"object"})");
  const auto ball = writer->AddSchema("petrel/Ball", "ros2msg", "float64 x\nfloat64 y\n");
  const auto c_pose = writer->AddChannel(pose, "/robot1/pose", "json", {{"robot", "1"}});
  const auto c_ball = writer->AddChannel(ball, "/ball", "cdr");
  const auto c_log = writer->AddChannel(0, "/log", "text");
  const std::uint64_t t0 = 1'700'000'000'000'000'000ULL;
  // Per step of 10 ms: a pose; every other step a ball seen 25 ms ago (late);
  // every fifth step a log line.
  std::uint32_t seq = 0;
  for (int i = 0; i < 50; ++i) {
    const std::uint64_t t = t0 + static_cast<std::uint64_t>(i) * 10'000'000;
    const std::string p = R"({"x":)" + std::to_string(i) + "}";
    writer->Write(c_pose, seq++, t, t, reinterpret_cast<const std::uint8_t*>(p.data()), p.size());
    if (i % 2 == 1 || i == 0) {  // 26 balls
      const std::string b(40, static_cast<char>('a' + i % 26));
      const std::uint64_t seen = t + 100'000'000 - 25'000'000;  // t0 + 75 ms at i = 0
      writer->Write(c_ball, seq++, seen - 100'000'000, seen,
                    reinterpret_cast<const std::uint8_t*>(b.data()), b.size());
    }
    if (i % 5 == 0) {  // 10 log lines
      const std::string l = "step " + std::to_string(i);
      writer->Write(c_log, seq++, t, t, reinterpret_cast<const std::uint8_t*>(l.data()), l.size());
    }
    if (crash && i == 29) {
      writer->Flush();
      std::_Exit(0);  // no Close, no destructors: what a SIGKILL leaves
    }
  }
  writer->Close();
  return 0;
}
