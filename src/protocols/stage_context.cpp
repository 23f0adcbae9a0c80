#include "protocols/stage_context.hpp"

#include "core/enum_names.hpp"

namespace gs::protocols {

const char* to_string(StageEnd end) {
  static constexpr EnumName<StageEnd> kNames[] = {{StageEnd::completed, "completed"},
                                                  {StageEnd::criterion, "criterion"},
                                                  {StageEnd::stopped, "stopped"}};
  return enum_name(kNames, end);
}

}  // namespace gs::protocols
