#pragma once
// Shared by the config tests: the problems of loading a YAML text that must fail to load.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mfswarm/config/load.hpp"

namespace mfswarm::test {

// The problems of loading `yaml` (named `source`); fails the test when it loads.
inline std::vector<Problem> problems_of(const std::string& yaml,
                                        const std::vector<std::string>& overrides = {},
                                        const std::string& source = "t.yaml") {
  try {
    load_scenario_string(yaml, source, overrides);
  } catch (const InputError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "loaded without error:\n" << yaml;
  return {};
}

// The one problem's text ("file:line:column: key: message"); fails the test unless there is one.
inline std::string only(const std::vector<Problem>& p) {
  EXPECT_EQ(p.size(), 1u);
  return p.empty() ? "" : p.front().str();
}

}  // namespace mfswarm::test
