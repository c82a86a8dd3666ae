// The forger of the trust tests: holds the run's signing key (the
// development key), writes an edited dossier.json, signs it, renders its
// page anew, checks that the signature and the files verify, and returns
// what `roadtest verify --rescore` says.
#pragma once

#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "reports/signing.h"
#include "road_test_helpers.h"

namespace roadtest_it {

inline Result ForgeAndRescore(const std::string& out, const json& edited) {
  const auto key =
      roadtest::reports::LoadPrivateKey(ConfigHome() + "/roadtest/development-key.pem");
  const std::string body = edited.dump(2) + "\n";
  std::ofstream(out + "/dossier.json", std::ios::binary | std::ios::trunc) << body;
  std::ofstream(out + "/dossier.json.dsse", std::ios::binary | std::ios::trunc)
      << roadtest::reports::Sign(body, key) << "\n";
  EXPECT_EQ(
      Sh(Bin() + "/roadtest render " + out + "/dossier.json -o " + out + "/dossier.html").exit_code,
      0);
  const std::string verify =
      Bin() + "/roadtest verify " + out + "/dossier.json.dsse --key " + out + "/signing-key.pub";
  EXPECT_EQ(Sh(verify).exit_code, 0);  // signature and files are fine
  return Sh(verify + " --rescore");
}

}  // namespace roadtest_it
