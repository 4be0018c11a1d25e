#pragma once
// What a service codel returns: success, or a typed exception with a message
// for people. Exceptions must be declared in the module's spec.
#include <string>

namespace hibre::rt {

struct Outcome {
  bool ok = true;
  std::string exception;  // with !ok: the declared exception's name
  std::string message;

  static Outcome Ok() { return {}; }
  static Outcome Error(std::string exception, std::string message) {
    return {false, std::move(exception), std::move(message)};
  }
};

// Built-in exceptions every module may raise on any request.
namespace exc {
inline const char* const kUnknownService = "unknown_service";
inline const char* const kBadPayload = "bad_payload";        // undecodable or wrong type
inline const char* const kInvalidArgument = "invalid_argument";  // decoded, but a value is wrong
inline const char* const kInternal = "internal_error";
}  // namespace exc

}  // namespace hibre::rt
