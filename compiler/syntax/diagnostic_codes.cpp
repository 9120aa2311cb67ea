#include "compiler/syntax/diagnostic_codes.h"

namespace ctl {

const std::vector<DiagCodeInfo>& diagCodes() {
  static const std::vector<DiagCodeInfo> table = {
#define CTL_DIAGNOSTIC_INFO(name, code, severity, doc) \
  {DiagCode::name, code, Severity::severity, doc},
      CTL_DIAGNOSTIC_CODES(CTL_DIAGNOSTIC_INFO)
#undef CTL_DIAGNOSTIC_INFO
  };
  return table;
}

const DiagCodeInfo& diagCodeInfo(DiagCode id) {
  static const DiagCodeInfo none{DiagCode::None, "", Severity::Error, ""};
  if (id == DiagCode::None) return none;
  return diagCodes()[size_t(id) - 1];  // the table follows the enum, after None
}

std::optional<DiagCode> diagCodeNamed(std::string_view code) {
  for (const auto& c : diagCodes())
    if (c.code == code) return c.id;
  return {};
}

}  // namespace ctl
