#include "mfswarm/study/value_list.hpp"

#include <cmath>
#include <cstdio>

#include "mfswarm/core/error.hpp"

namespace mfswarm::study {
namespace {

constexpr int kMaxValues = 100000;  // a range longer than this is a typo, not a table

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::string format15(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

void expand_range(const std::string& flag, const std::string& token, std::size_t c1,
                  std::vector<std::string>& out) {
  const std::size_t c2 = token.find(':', c1 + 1);
  if (c2 == std::string::npos || token.find(':', c2 + 1) != std::string::npos)
    throw InputError(flag, "range '" + token + "' must be start:stop:step");
  const double start = parse_number(flag, trim(token.substr(0, c1)));
  const double stop = parse_number(flag, trim(token.substr(c1 + 1, c2 - c1 - 1)));
  const double step = parse_number(flag, trim(token.substr(c2 + 1)));
  if (!(step > 0.0) || stop < start)
    throw InputError(flag, "range '" + token + "' needs step > 0 and stop >= start");
  if ((stop - start) / step > kMaxValues)
    throw InputError(
        flag, "range '" + token + "' has more than " + std::to_string(kMaxValues) + " values");
  // The count comes first: stepping v until it passes stop never ends where start + step rounds
  // back to start (e.g. 2:2:1e-62, found by fuzz_value_list).
  const long n = static_cast<long>(std::floor((stop - start) / step + 1e-9));
  for (long k = 0; k <= n; ++k) out.push_back(format15(start + static_cast<double>(k) * step));
}

}  // namespace

double parse_number(const std::string& flag, const std::string& token) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(token, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != token.size() || !std::isfinite(v))
    throw InputError(flag, "'" + token + "' is not a number");
  return v;
}

std::vector<std::string> expand_values(const std::string& flag,
                                       const std::vector<std::string>& items) {
  std::vector<std::string> out;
  for (const std::string& item : items) {
    std::size_t begin = 0;
    while (begin <= item.size()) {
      const std::size_t comma = std::min(item.find(',', begin), item.size());
      const std::string token = trim(item.substr(begin, comma - begin));
      begin = comma + 1;
      if (token.empty()) throw InputError(flag, "empty value in '" + item + "'");
      const std::size_t colon = token.find(':');
      if (colon == std::string::npos)
        out.push_back(token);
      else
        expand_range(flag, token, colon, out);
    }
  }
  if (out.empty()) throw InputError(flag, "no values given");
  return out;
}

std::vector<double> parse_numbers(const std::string& flag, const std::vector<std::string>& items) {
  std::vector<double> out;
  for (const std::string& token : expand_values(flag, items))
    out.push_back(parse_number(flag, token));
  return out;
}

}  // namespace mfswarm::study
