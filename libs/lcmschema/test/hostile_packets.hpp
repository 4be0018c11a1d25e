#pragma once
// The packets of issue 9, built with lcm-gen's own classes: each claims 2 GB
// in a length field, which lcm-gen's decoder allocated and zeroed before it
// found the bytes missing.
#include <hibre/image_t.hpp>
#include <hibre/request_t.hpp>

#include "wire_edit.hpp"

namespace hibre::lcmschema::test {

template <class T>
Bytes encode_cpp(const T& msg) {
  Bytes out(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(out.data(), 0, static_cast<int>(out.size()));
  return out;
}

// 44 bytes: a request whose payload_size, its last member, is 0x7fffffff.
inline Bytes dos_request() {
  hibre::request_t r{};
  r.header.client = "hibre-cli";
  r.header.request_id = 1;
  r.service = "Abort";
  Bytes b = encode_cpp(r);
  put_be(b, b.size() - 4, 4, 0x7fffffff);
  return b;
}

// A 640x480 camera frame header whose size, just before the (absent) pixels, is 0x7fffffff.
inline Bytes dos_image() {
  hibre::image_t image{};
  image.width = 640;
  image.height = 480;
  Bytes b = encode_cpp(image);
  put_be(b, b.size() - 4, 4, 0x7fffffff);
  return b;
}

}  // namespace hibre::lcmschema::test
