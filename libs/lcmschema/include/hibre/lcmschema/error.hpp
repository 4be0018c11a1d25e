#pragma once
// The three ways a schema-driven codec can be handed bad input. Each message
// says what is wrong and where: the file and line of a .lcm text, the field
// path of a JSON value, or the byte offset and field of an LCM buffer.
#include <stdexcept>
#include <string>

namespace hibre::lcmschema {

// A .lcm text that does not parse, or that lcm-gen would reject (unknown type,
// bad array size, duplicate name...). Message: "file:line: what".
class SchemaError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A type name that the registry does not know (or that is ambiguous).
class LookupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// JSON that does not fit the type. Message: "field.path[2].x: what".
class EncodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bytes that are not a valid encoding of the type: truncated, wrong
// fingerprint, negative array size, trailing bytes...
class DecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hibre::lcmschema
