#include "protocols/stage_context.hpp"

namespace gs::protocols {

const char* to_string(StageEnd end) {
  switch (end) {
    case StageEnd::completed:
      return "completed";
    case StageEnd::criterion:
      return "criterion";
    case StageEnd::stopped:
      return "stopped";
  }
  return "?";
}

}  // namespace gs::protocols
