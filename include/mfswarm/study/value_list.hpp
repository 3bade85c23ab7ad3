#pragma once
// Value lists on the command line, shared by `channel` (--height, --d2d) and `sweep` (--values):
// comma-separated items, each a value or a numeric range start:stop:step (stop included when a
// step lands on it within rounding).
#include <string>
#include <vector>

namespace mfswarm::study {

// One number, the whole token; InputError naming `flag` otherwise.
double parse_number(const std::string& flag, const std::string& token);

// The tokens of every item, in order, with ranges expanded to numbers written with 15
// significant digits (so 0:1:0.1 gives 0.3, not 0.30000000000000004). Tokens that are not ranges
// are kept as written (a sweep may list enum names). Throws InputError for an empty token, a bad
// range or more than 100000 values.
std::vector<std::string> expand_values(const std::string& flag,
                                       const std::vector<std::string>& items);

// expand_values, with every token a number.
std::vector<double> parse_numbers(const std::string& flag, const std::vector<std::string>& items);

}  // namespace mfswarm::study
