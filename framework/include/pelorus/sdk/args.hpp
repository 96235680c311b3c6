// Command-line options, for the commands a plugin registers
// (PEL_REGISTER_COMMAND) and the host's own: one way to walk the arguments and
// take an option's value, and one check for a number, refused with the same
// words everywhere ("OPT needs a value", "OPT expects a number in [LO, HI],
// got 'V'"), so that a user reads the same from `pelorus run` and from
// `pelorus eval`.
#pragma once

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pelorus {

/// The number `v` given to option `opt`; std::invalid_argument unless all of `v` is a finite
/// number in [lo, hi].
inline double parse_number_arg(const std::string& opt, const std::string& v, double lo, double hi) {
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || !end || *end || !std::isfinite(d) || d < lo || d > hi) {
    std::ostringstream o;
    o << opt << " expects a number in [" << lo << ", " << hi << "], got '" << v << "'";
    throw std::invalid_argument(o.str());
  }
  return d;
}

/// Walks a command's arguments, `for (ArgReader r(args); r.next();)`: `arg()` is the current
/// one, `value()` takes the one after it as the current option's value.
class ArgReader {
 public:
  explicit ArgReader(const std::vector<std::string>& args) : args_(args) {}
  bool next() { return ++i_ < args_.size(); }
  const std::string& arg() const { return args_[i_]; }
  /// std::invalid_argument "OPT needs a value" when the current option is the last argument.
  const std::string& value() {
    if (i_ + 1 >= args_.size()) throw std::invalid_argument(arg() + " needs a value");
    return args_[++i_];
  }

 private:
  const std::vector<std::string>& args_;
  size_t i_ = size_t(-1);
};

}  // namespace pelorus
