// Five processes issuing certificates for one run at once, and what their chain must be: one
// original and four amendments, each replacing the one before (issue 39: the chain forked,
// four certificates all "replacing" the first, as each had looked up the run's latest before
// its transaction). Shared by the certificate tests and the fault campaign.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace accelcal::testing {

/// Issues five certificates of run 1 in `db` at once with the lab `lab`; empty when they make
/// one chain, else what is wrong with it.
inline std::string five_issuers_chain_problem(const std::string& db, const std::string& lab) {
  std::vector<std::unique_ptr<Background>> issuers;
  for (int k = 0; k < 5; ++k) {
    issuers.push_back(
        std::make_unique<Background>(std::vector<std::string>{"certificate", "issue", "--run", "1",
                                                              "--db", db, "--lab", lab, "--json"},
                                     temp_path("chain-issuer-" + std::to_string(k) + ".log")));
  }
  std::string problem;
  for (auto& p : issuers) {
    if (p->wait(120.0) != 0) problem += "an issuer failed; ";
  }
  const auto listed = run_accelcal({"certificate", "list", "--db", db, "--json"});
  const auto list = nlohmann::json::parse(listed.out, nullptr, false);
  if (!list.is_array() || list.size() != 5) return problem + "not five certificates: " + listed.out;
  std::set<std::string> replaced;
  int originals = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i]["replaces"].is_null()) {
      ++originals;
      if (i != 0) problem += "an original after the first; ";
    } else if (list[i]["replaces"] != list[i - 1]["number"]) {
      problem += "certificate " + std::to_string(i + 1) + " does not replace the one before; ";
    } else {
      replaced.insert(list[i]["replaces"].get<std::string>());
    }
  }
  if (originals != 1) problem += std::to_string(originals) + " originals; ";
  if (replaced.size() != 4) problem += "a certificate replaced twice (a fork); ";
  return problem;
}

}  // namespace accelcal::testing
