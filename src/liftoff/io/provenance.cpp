#include "liftoff/io/provenance.hpp"

#include <IpoptConfig.h>
#include <fmt/format.h>
#include <openssl/evp.h>

#include <memory>
#include <nlopt.hpp>
#include <stdexcept>

#include "liftoff/io/version.hpp"

namespace liftoff::io {

std::string sha256_hex(std::string_view bytes) {
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1 ||
      EVP_DigestUpdate(ctx.get(), bytes.data(), bytes.size()) != 1 ||
      EVP_DigestFinal_ex(ctx.get(), digest, &length) != 1)
    throw std::runtime_error("SHA-256 (OpenSSL EVP) failed");
  std::string hex;
  hex.reserve(2 * length);
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

std::string solver_version(design::Solver solver) {
  switch (solver) {
    case design::Solver::ipopt: return IPOPT_VERSION;
    case design::Solver::slsqp: {
      int major = 0, minor = 0, bugfix = 0;
      nlopt::version(major, minor, bugfix);
      return fmt::format("{}.{}.{}", major, minor, bugfix);
    }
  }
  return "";
}

std::string version_text() {
  return fmt::format("liftoff {}\nresult schema_version {}\nIPOPT {} (solver ipopt)\nNLopt {} (solver slsqp)",
                     kProgramVersion, kResultSchemaVersion, solver_version(design::Solver::ipopt), solver_version(design::Solver::slsqp));
}

void add_provenance(nlohmann::json& result, const Mission& mission, std::optional<design::Solver> solver) {
  result["schema_version"] = kResultSchemaVersion;
  result["program"] = {{"name", "liftoff"}, {"version", kProgramVersion}};
  result["mission_file"] = {{"path", mission.source_file},
                            {"sha256", mission.source_sha256.empty() ? nlohmann::json(nullptr)
                                                                     : nlohmann::json(mission.source_sha256)}};
  if (solver) {
    result["solver"]["name"] = design::name_of(*solver);
    result["solver"]["version"] = solver_version(*solver);
  }
}

}  // namespace liftoff::io
