#include "predict/model.hpp"

namespace hydrocast::predict {

int RegimeRule::regime(const Features& f) const {
  double v = f.pn;
  if (variable == "T") {
    v = f.temp;
  } else if (variable == "qs") {
    v = f.qs;
  }
  if (v < thresholds[0]) return 0;
  if (v < thresholds[1]) return 1;
  return 2;
}

}  // namespace hydrocast::predict
