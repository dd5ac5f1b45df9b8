// DDS Security's files, checked with OpenSSL before Fast DDS reads them: Fast
// DDS 2.9 reports a bad file as "Error creating participant" (or a handshake
// that never completes), without the file or the reason.
#include "security.h"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <regex>
#include <vector>

namespace petrel::comms {
namespace {

namespace fs = std::filesystem;

template <typename T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using X509Ptr = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreContext = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

constexpr const char* kMadeBy = "deploy/security/make-pki.sh";

// OpenSSL's last error as text (and the queue emptied), or "" if none.
std::string OpenSslError() {
  std::string text;
  while (const unsigned long e = ERR_get_error()) {
    char buffer[256];
    ERR_error_string_n(e, buffer, sizeof(buffer));
    if (text.empty()) text = buffer;
  }
  return text.empty() ? "" : " (" + text + ")";
}

// @p path opened for reading; throws naming @p what it should be.
Bio OpenFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw CommsError(path + ": no such file: expected " + what + " (made by " + kMadeBy + ")");
  }
  Bio bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) throw CommsError(path + ": cannot be read" + OpenSslError() + ": expected " + what);
  return bio;
}

X509Ptr ReadCertificate(const std::string& path, const std::string& what) {
  Bio bio = OpenFile(path, what);
  X509Ptr cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) {
    throw CommsError(path + ": not a PEM certificate" + OpenSslError() + ": expected " + what);
  }
  return cert;
}

// A callback that gives no password: an encrypted key fails to load (Fast DDS
// would need its password in a property; Petrel's keys have none).
int NoPassword(char*, int, int, void*) {
  return 0;
}

std::string SubjectRfc2253(X509* cert) {
  Bio out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

// A distinguished name without blanks around ',' and '=', as Fast DDS compares them.
std::string Normalized(const std::string& name) {
  static const std::regex kBlanks(R"(\s*([,=])\s*)");
  std::string out = std::regex_replace(name, kBlanks, "$1");
  while (!out.empty() && std::isspace(static_cast<unsigned char>(out.back()))) out.pop_back();
  while (!out.empty() && std::isspace(static_cast<unsigned char>(out.front()))) out.erase(0, 1);
  return out;
}

// The signed text of the S/MIME document @p path, verified against @p store
// the way Access-Permissions does it (text/plain content, signer chained to the CA).
std::string VerifySigned(const std::string& path, const std::string& what, X509_STORE* store,
                         const std::string& ca_path) {
  Bio bio = OpenFile(path, what);
  BIO* content_raw = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(bio.get(), &content_raw));
  Bio content(content_raw);
  if (!p7) {
    throw CommsError(path + ": not an S/MIME signed document" + OpenSslError() + ": expected " +
                     what + " (openssl smime -sign -text)");
  }
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store, content.get(), out.get(), PKCS7_TEXT) != 1) {
    throw CommsError(path + ": its signature does not verify against " + ca_path + OpenSslError() +
                     ": expected " + what + ", signed by that CA");
  }
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

}  // namespace

std::string RobotIdentity(const std::string& team, int robot) {
  return "robot-" + team + "-" + std::to_string(robot);
}

SecurityFiles CheckSecurityFiles(const SecurityConfig& config) {
  std::error_code ec;
  const fs::path dir = fs::absolute(config.directory, ec);
  if (!fs::is_directory(dir, ec)) {
    throw CommsError("security directory '" + config.directory +
                     "' does not exist: expected a directory made by " + kMadeBy);
  }
  const fs::path identities = dir / "identities";
  if (config.identity.empty() || !fs::is_directory(identities / config.identity, ec)) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(identities, ec)) {
      if (entry.is_directory()) names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    std::string known;
    for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
    throw CommsError("security identity '" + config.identity + "' is not in " +
                     identities.string() + ": expected one of: " +
                     (known.empty()
                          ? "(none: is this a directory made by " + std::string(kMadeBy) + "?)"
                          : known));
  }
  const fs::path own = identities / config.identity;
  SecurityFiles files;
  files.ca = (dir / "ca.pem").string();
  files.governance = (dir / "governance.p7s").string();
  files.certificate = (own / "cert.pem").string();
  files.private_key = (own / "key.pem").string();
  files.permissions = (own / "permissions.p7s").string();

  X509Ptr ca = ReadCertificate(files.ca, "the CA's certificate");
  X509Ptr cert = ReadCertificate(
      files.certificate, "identity " + config.identity + "'s certificate, signed by " + files.ca);
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca.get());
  {
    StoreContext ctx(X509_STORE_CTX_new());
    X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
    if (X509_verify_cert(ctx.get()) != 1) {
      throw CommsError(files.certificate + ": " +
                       X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())) +
                       ": expected a currently valid certificate signed by " + files.ca);
    }
  }
  {
    Bio bio = OpenFile(files.private_key, "identity " + config.identity + "'s private key");
    Key key(PEM_read_bio_PrivateKey(bio.get(), nullptr, NoPassword, nullptr));
    if (!key) {
      throw CommsError(files.private_key + ": not an unencrypted PEM private key" + OpenSslError() +
                       ": expected the key of " + files.certificate);
    }
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      ERR_clear_error();
      throw CommsError(files.private_key + ": is not the key of " + files.certificate +
                       ": expected the key made with that certificate");
    }
  }
  VerifySigned(files.governance, "the signed governance document", store.get(), files.ca);
  const std::string permissions =
      VerifySigned(files.permissions, "identity " + config.identity + "'s signed permissions",
                   store.get(), files.ca);
  const std::string subject = Normalized(SubjectRfc2253(cert.get()));
  static const std::regex kSubject("<subject_name>([^<]*)</subject_name>");
  bool granted = false;
  std::string named;
  for (auto it = std::sregex_iterator(permissions.begin(), permissions.end(), kSubject);
       it != std::sregex_iterator(); ++it) {
    const std::string s = Normalized((*it)[1].str());
    granted = granted || s == subject;
    named += (named.empty() ? "'" : ", '") + s + "'";
  }
  if (!granted) {
    throw CommsError(files.permissions + ": grants " + (named.empty() ? "no subject" : named) +
                     ", not the certificate's subject '" + subject + "' (" + files.certificate +
                     "): expected the permissions made with that certificate");
  }
  return files;
}

namespace internal {

void ApplySecurity(const SecurityConfig& config,
                   eprosima::fastrtps::rtps::PropertyPolicy* properties) {
  const SecurityFiles files = CheckSecurityFiles(config);
  auto& p = properties->properties();
  auto set = [&p](const std::string& name, const std::string& value) {
    p.emplace_back(name, value);
  };
  const std::string uri = "file://";
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", uri + files.ca);
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri + files.certificate);
  set("dds.sec.auth.builtin.PKI-DH.private_key", uri + files.private_key);
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri + files.ca);
  set("dds.sec.access.builtin.Access-Permissions.governance", uri + files.governance);
  set("dds.sec.access.builtin.Access-Permissions.permissions", uri + files.permissions);
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace internal
}  // namespace petrel::comms
