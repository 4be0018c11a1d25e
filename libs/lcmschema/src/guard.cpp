#include "hibre/lcmschema/guard.hpp"

#include <algorithm>
#include <set>

#include "layout.hpp"
#include "path.hpp"

namespace hibre::lcmschema {

namespace {

using detail::element_min_size;
using detail::hex;
using detail::Path;
using detail::read_signed;

// Check: a verdict only, nothing built (the path of every message). Explain:
// the reason, with the field's path. List: the reason and every length field.
enum class Mode { Check, Explain, List };

template <Mode M>
class Walker {
 public:
  Walker(const StructType& root, const uint8_t* data, size_t size)
      : root_(root), data_(data), size_(size) {}

  bool run(size_t max_size) {
    const Path top;
    if (data_ == nullptr && size_ > 0) return fail(top, [] { return std::string("no data"); });
    if (size_ > max_size)
      return fail(top, [&] {
        return "message of " + std::to_string(size_) + " bytes, more than the " +
               std::to_string(max_size) + " a " + root_.full_name + " may take here";
      });
    if (size_ < 8)
      return fail(top, [&] { return "message of " + std::to_string(size_) + " bytes: no fingerprint"; });
    const auto fp = static_cast<int64_t>(detail::get_be(data_, 8));
    if (fp != root_.fingerprint)
      return fail(top, [&] { return "fingerprint " + hex(fp) + " is not " + hex(root_.fingerprint); });
    pos_ = 8;
    if (!walk_struct(root_, top, 0)) return false;
    if (pos_ != size_)
      return fail(top, [&] {
        return std::to_string(size_ - pos_) + " bytes after the end of the message (" +
               std::to_string(pos_) + " bytes)";
      });
    return true;
  }

  std::string error;
  std::vector<LengthField> fields;

 private:
  template <class Describe>
  bool fail(const Path& p, Describe&& describe) {
    if constexpr (M != Mode::Check) {
      const std::string where = p.str("");
      error = root_.full_name + (where.empty() ? "" : "." + where) + ": " + describe();
    }
    return false;
  }

  size_t left() const { return size_ - pos_; }

  bool need(size_t bytes, const Path& p, const char* what) {
    if (left() >= bytes) return true;
    return fail(p, [&] {
      return std::string(what) + " needs " + std::to_string(bytes) + " bytes at byte " +
             std::to_string(pos_) + ", " + std::to_string(left()) + " left";
    });
  }

  void record(const Path& p, int width, int64_t value, bool is_string) {
    if constexpr (M == Mode::List)
      fields.push_back({pos_, width, value, is_string, p.str(root_.full_name)});
  }

  // Is member i of t the size of a later array? (List mode only: a scan.)
  static bool sizes_an_array(const StructType& t, size_t i) {
    for (const auto& m : t.members)
      for (const auto& d : m.dims)
        if (d.variable && d.size_member == static_cast<int>(i)) return true;
    return false;
  }

  bool walk_struct(const StructType& t, const Path& path, int depth) {
    if (depth > detail::kMaxDepth)
      return fail(path, [] { return "nested deeper than " + std::to_string(detail::kMaxDepth) + " structs"; });
    // The values of this struct's integer members, by member index: the
    // sizes of its later arrays. On the stack for every hibre type.
    constexpr size_t kInline = 32;
    int64_t inline_values[kInline];
    std::vector<int64_t> more;
    int64_t* values = inline_values;
    if (t.members.size() > kInline) {
      more.resize(t.members.size());
      values = more.data();
    }
    for (size_t i = 0; i < t.members.size(); ++i) {
      const Member& m = t.members[i];
      const Path p = path.child(m.name);
      bool ok = true;
      if (!m.dims.empty()) {
        ok = walk_array(m, values, p, depth);
      } else if (m.kind == Kind::Struct) {
        ok = walk_struct(*m.struct_type, p, depth + 1);
      } else if (m.kind == Kind::String) {
        ok = walk_string(p);
      } else {
        const int ws = wire_size(m.kind);
        if (!need(static_cast<size_t>(ws), p, kind_name(m.kind))) return false;
        if (is_integer(m.kind)) {
          values[i] = read_signed(data_ + pos_, ws);
          if constexpr (M == Mode::List)
            if (sizes_an_array(t, i)) record(p, ws, values[i], false);
        }
        pos_ += static_cast<size_t>(ws);
      }
      if (!ok) return false;
    }
    return true;
  }

  bool walk_string(const Path& p) {
    if (!need(4, p, "a string length")) return false;
    const int64_t length = read_signed(data_ + pos_, 4);
    record(p, 4, length, true);
    pos_ += 4;
    // lcm-gen assigns length - 1 characters: 0 or less throws.
    if (length < 1)
      return fail(p, [&] {
        return "string length " + std::to_string(length) + " at byte " + std::to_string(pos_ - 4) +
               " (it counts the final NUL: at least 1)";
      });
    if (static_cast<uint64_t>(length) > left())
      return fail(p, [&] {
        return "string of " + std::to_string(length) + " bytes at byte " + std::to_string(pos_) +
               ", " + std::to_string(left()) + " left";
      });
    pos_ += static_cast<size_t>(length);
    return true;
  }

  bool walk_array(const Member& m, const int64_t* values, const Path& p, int depth) {
    for (const auto& d : m.dims) {  // all sizes, even those an empty outer dimension never reaches
      if (d.variable && values[d.size_member] < 0)
        return fail(p, [&] {
          return "negative array size " + d.size_text + " = " + std::to_string(values[d.size_member]);
        });
    }
    return walk_dim(m, 0, values, p, depth);
  }

  bool walk_dim(const Member& m, size_t d, const int64_t* values, const Path& p, int depth) {
    const Dimension& dim = m.dims[d];
    const int64_t count = dim.variable ? values[dim.size_member] : dim.fixed_size;
    const int64_t each = element_min_size(m, d + 1);
    if (each > 0) {
      if (static_cast<uint64_t>(count) > left() / static_cast<uint64_t>(each))
        return fail(p, [&] {
          return std::to_string(count) + " elements of at least " + std::to_string(each) +
                 " bytes at byte " + std::to_string(pos_) + ", " + std::to_string(left()) +
                 " bytes left";
        });
    } else {
      empty_budget_ -= count;
      if (empty_budget_ < 0)
        return fail(p, [&] {
          return "more than " + std::to_string(detail::kMaxEmptyElements) +
                 " array elements that take no bytes";
        });
    }
    const bool last = d + 1 == m.dims.size();
    if (last && m.kind != Kind::Struct && m.kind != Kind::String) {
      pos_ += static_cast<size_t>(count * each);  // within left(), checked above
      return true;
    }
    for (int64_t i = 0; i < count; ++i) {
      const Path pi = p.at(i);
      const bool ok = !last                      ? walk_dim(m, d + 1, values, pi, depth)
                      : m.kind == Kind::Struct ? walk_struct(*m.struct_type, pi, depth + 1)
                                               : walk_string(pi);
      if (!ok) return false;
    }
    return true;
  }

  const StructType& root_;
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
  int64_t empty_budget_ = detail::kMaxEmptyElements;
};

// Sizes beyond this are "unbounded": no sensible message comes near.
constexpr size_t kUnbounded = size_t{1} << 40;

size_t saturating_mul(size_t a, size_t b) {
  if (a == 0 || b == 0) return 0;
  return a > kUnbounded / b ? kUnbounded : std::min(a * b, kUnbounded);
}

size_t max_size_no_hash(const StructType& t, std::set<const StructType*>& on_path) {
  if (!on_path.insert(&t).second) return kUnbounded;  // recursive: as deep as the size allows
  size_t total = 0;
  for (const auto& m : t.members) {
    size_t count = 1;
    for (const auto& d : m.dims) {
      if (!d.variable) {
        count = saturating_mul(count, static_cast<size_t>(d.fixed_size));
        continue;
      }
      const Kind k = t.members[static_cast<size_t>(d.size_member)].kind;
      count = saturating_mul(count, k == Kind::Int8 ? 127 : k == Kind::Int16 ? 32767 : kUnbounded);
    }
    const size_t each = m.kind == Kind::Struct   ? max_size_no_hash(*m.struct_type, on_path)
                        : m.kind == Kind::String ? kUnbounded
                                                 : static_cast<size_t>(wire_size(m.kind));
    total = std::min(total + saturating_mul(count, each), kUnbounded);
  }
  on_path.erase(&t);
  return total;
}

}  // namespace

Guard::Guard(const StructType& type, size_t max_size) : type_(&type), max_size_(max_size) {}

bool Guard::accepts(const uint8_t* data, size_t size) const noexcept {
  return Walker<Mode::Check>(*type_, data, size).run(max_size_);
}

std::string Guard::explain(const uint8_t* data, size_t size) const {
  Walker<Mode::Explain> w(*type_, data, size);
  return w.run(max_size_) ? std::string() : w.error;
}

std::vector<LengthField> length_fields(const StructType& type, const uint8_t* data, size_t size) {
  Walker<Mode::List> w(type, data, size);
  if (!w.run(SIZE_MAX)) return {};
  return std::move(w.fields);
}

std::optional<size_t> max_encoded_size(const StructType& type) {
  std::set<const StructType*> on_path;
  const size_t n = max_size_no_hash(type, on_path);
  if (n >= kUnbounded) return std::nullopt;
  return 8 + n;
}

}  // namespace hibre::lcmschema
