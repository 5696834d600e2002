#include "io/source.hpp"

namespace hydrocast::io {
namespace {
const int kRegistered = [] {
  qRegisterMetaType<SampleBatch>();
  qRegisterMetaType<LinkState>();
  qRegisterMetaType<LinkStats>();
  qRegisterMetaType<Event>();
  return 0;
}();
}  // namespace

const char* to_string(LinkState s) {
  switch (s) {
    case LinkState::closed:
      return "closed";
    case LinkState::connecting:
      return "connecting";
    case LinkState::identifying:
      return "identifying";
    case LinkState::streaming:
      return "streaming";
    case LinkState::lost:
      return "lost";
    case LinkState::failed:
      return "failed";
  }
  return "?";
}

}  // namespace hydrocast::io
