// io/provenance: SHA-256 against the FIPS 180-2 test vectors, solver versions, result fields.
#include <gtest/gtest.h>

#include <string>

#include "liftoff/io/provenance.hpp"
#include "liftoff/io/version.hpp"

using liftoff::io::sha256_hex;

TEST(Provenance, Sha256MatchesFips180Vectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Provenance, SolverVersionsAreKnown) {
  EXPECT_EQ(liftoff::io::solver_version(liftoff::design::Solver::ipopt).substr(0, 2), "3.");
  EXPECT_EQ(liftoff::io::solver_version(liftoff::design::Solver::slsqp).substr(0, 2), "2.");
}

TEST(Provenance, AddsVersionsAndHash) {
  liftoff::Mission m;
  m.source_file = "x.yaml";
  m.source_sha256 = sha256_hex("abc");
  nlohmann::json j;
  j["solver"] = {{"iterations", 3}};
  liftoff::io::add_provenance(j, m, liftoff::design::Solver::ipopt);
  EXPECT_EQ(j["schema_version"], liftoff::io::kResultSchemaVersion);
  EXPECT_EQ(j["program"]["version"], liftoff::io::kProgramVersion);
  EXPECT_EQ(j["mission_file"]["sha256"], m.source_sha256);
  EXPECT_EQ(j["solver"]["name"], "ipopt");
  EXPECT_EQ(j["solver"]["iterations"], 3);
  EXPECT_FALSE(j["solver"]["version"].get<std::string>().empty());
}
