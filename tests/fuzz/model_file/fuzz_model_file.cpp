// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target for the model file loader: any byte string is either a
// model or a ModelFileError; a loaded model serialises back to a document
// that loads to the same text, and the real-time predictor built from it
// runs on one sample.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "predict/model_file.hpp"
#include "predict/realtime.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  hydrocast::predict::Model m;
  try {
    m = hydrocast::predict::model_from_json_text(text, {});
  } catch (const hydrocast::predict::ModelFileError&) {
    return 0;
  }
  const std::string again = hydrocast::predict::model_to_json_text(m);
  if (hydrocast::predict::model_to_json_text(hydrocast::predict::model_from_json_text(again, {})) != again) {
    std::abort();
  }
  try {
    const hydrocast::predict::RealtimePredictor rt(m);
    hydrocast::predict::Features f;
    f.pn = 5e6;
    f.pr = 1e6;
    f.temp = 40;
    f.x = 0.1;
    (void)rt.predict(f);
  } catch (const std::invalid_argument&) {
    // A network wider than the real-time predictor's capacity.
  }
  return 0;
}
