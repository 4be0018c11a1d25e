#include "text_util.hpp"

#include "safe_text/safe_text.hpp"

namespace hibre::lcmschema::detail {

std::string show(const nlohmann::json& value) {
  constexpr size_t kMax = 60;
  std::string text = safe_text::dump_json(value);
  if (text.size() > kMax) text = text.substr(0, kMax - 3) + "...";
  return text;
}

std::string to_valid_utf8(std::string_view bytes) { return safe_text::valid_utf8(bytes); }

}  // namespace hibre::lcmschema::detail
