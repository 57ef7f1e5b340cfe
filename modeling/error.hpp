#pragma once

#include <stdexcept>

namespace srps {

// The base of every exception srps's libraries throw for bad input (a file that cannot be read or
// makes no sense, a data set whose cameras disagree, a carving with nothing left), each naming what
// is wrong. Callers catch it to tell the input's fault from misuse of the API
// (std::invalid_argument, std::out_of_range) and from bugs (std::logic_error).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace srps
