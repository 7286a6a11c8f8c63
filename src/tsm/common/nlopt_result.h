#pragma once
// A readable name of an NLopt result code (nlopt.h's nlopt_result, which
// nlopt::result mirrors), for the stage reports of every NLopt search.
#include <string>

namespace tsm {

inline std::string NloptResultName(int code) {
  switch (code) {
    case 1:
      return "success";
    case 2:
      return "stopval reached";
    case 3:
      return "ftol reached";
    case 4:
      return "xtol reached";
    case 5:
      return "evaluation budget reached";
    case 6:
      return "time budget reached";
    default:
      return "nlopt result " + std::to_string(code);
  }
}

}  // namespace tsm
