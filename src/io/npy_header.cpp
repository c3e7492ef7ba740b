// SPDX-License-Identifier: Apache-2.0
#include "npy_header.hpp"

#include <cstdint>
#include <limits>
#include <map>
#include <optional>

#include "io_error.hpp"

namespace ghpf::io::detail {
namespace {

// One value of the header dict: numpy writes only strings, booleans and tuples of integers.
struct DictValue {
  enum class Kind { kString, kBool, kTuple } kind = Kind::kString;
  std::string text;
  bool flag = false;
  std::vector<std::size_t> items;
};

// A recursive-descent reader for the small subset of Python literal syntax numpy uses.
class DictParser {
 public:
  DictParser(std::string_view text, const std::filesystem::path& file) : s_(text), file_(file) {}

  std::map<std::string, DictValue> parse() {
    std::map<std::string, DictValue> dict;
    expect('{');
    while (true) {
      skip_space();
      if (peek() == '}') break;
      const std::string key = string_literal();
      expect(':');
      skip_space();
      if (dict.count(key) != 0) error("key '" + key + "' appears twice");
      dict[key] = value();
      skip_space();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() != '}') error("expected ',' or '}'");
    }
    ++pos_;
    skip_space();
    if (pos_ != s_.size()) error("unexpected text after the closing '}'");
    return dict;
  }

 private:
  [[noreturn]] void error(const std::string& what) const {
    fail(ErrorCode::kFormat, file_,
         "bad .npy header dict at character " + std::to_string(pos_ + 1) + ": " + what);
  }

  char peek() const { return pos_ < s_.size() ? s_[pos_] : '\0'; }

  void skip_space() {
    while (pos_ < s_.size() &&
           (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r')) {
      ++pos_;
    }
  }

  void expect(char c) {
    skip_space();
    if (peek() != c) error(std::string("expected '") + c + "'");
    ++pos_;
  }

  std::string string_literal() {
    skip_space();
    const char quote = peek();
    if (quote != '\'' && quote != '"') error("expected a quoted string");
    const std::size_t start = ++pos_;
    while (pos_ < s_.size() && s_[pos_] != quote) ++pos_;
    if (pos_ >= s_.size()) error("unterminated string");
    return std::string(s_.substr(start, pos_++ - start));
  }

  std::size_t integer() {
    skip_space();
    std::size_t value = 0;
    const std::size_t start = pos_;
    while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') {
      const std::size_t digit = static_cast<std::size_t>(s_[pos_] - '0');
      if (value > (std::numeric_limits<std::size_t>::max() - digit) / 10) {
        fail(ErrorCode::kTooLarge, file_, ".npy shape has an absurdly large dimension");
      }
      value = value * 10 + digit;
      ++pos_;
    }
    if (pos_ == start) error("expected a non-negative integer in the shape");
    if (peek() == 'L') ++pos_;  // Python 2 long literals, from very old numpy versions
    return value;
  }

  DictValue value() {
    DictValue v;
    const char c = peek();
    if (c == '\'' || c == '"') {
      v.kind = DictValue::Kind::kString;
      v.text = string_literal();
    } else if (s_.substr(pos_, 4) == "True") {
      v.kind = DictValue::Kind::kBool;
      v.flag = true;
      pos_ += 4;
    } else if (s_.substr(pos_, 5) == "False") {
      v.kind = DictValue::Kind::kBool;
      pos_ += 5;
    } else if (c == '(') {
      v.kind = DictValue::Kind::kTuple;
      ++pos_;
      while (true) {
        skip_space();
        if (peek() == ')') break;
        v.items.push_back(integer());
        skip_space();
        if (peek() == ',') {
          ++pos_;
        } else if (peek() != ')') {
          error("expected ',' or ')' in the shape");
        }
      }
      ++pos_;
    } else {
      error("expected a string, True, False or a tuple");
    }
    return v;
  }

  std::string_view s_;
  const std::filesystem::path& file_;
  std::size_t pos_ = 0;
};

struct TypeInfo {
  NpyType type;
  std::size_t size;
};

std::optional<TypeInfo> type_of(const std::string& descr) {
  if (descr == "<f4") return TypeInfo{NpyType::kFloat32, 4};
  if (descr == "<f8") return TypeInfo{NpyType::kFloat64, 8};
  if (descr == "|u1" || descr == "<u1") return TypeInfo{NpyType::kUint8, 1};
  if (descr == "<u2") return TypeInfo{NpyType::kUint16, 2};
  if (descr == "<i2") return TypeInfo{NpyType::kInt16, 2};
  return std::nullopt;
}

}  // namespace

NpyHeader parse_npy_dict(std::string_view dict_text, const std::filesystem::path& file) {
  const auto dict = DictParser(dict_text, file).parse();
  for (const char* key : {"descr", "fortran_order", "shape"}) {
    if (dict.count(key) == 0) {
      fail(ErrorCode::kFormat, file, std::string(".npy header has no '") + key + "' key");
    }
  }
  if (dict.size() != 3) {
    for (const auto& [key, unused] : dict) {
      if (key != "descr" && key != "fortran_order" && key != "shape") {
        fail(ErrorCode::kFormat, file, ".npy header has an unexpected key '" + key + "'");
      }
    }
  }
  const DictValue& descr = dict.at("descr");
  const DictValue& fortran = dict.at("fortran_order");
  const DictValue& shape = dict.at("shape");
  if (descr.kind != DictValue::Kind::kString) {
    fail(ErrorCode::kFormat, file,
         ".npy 'descr' is not a dtype string (structured arrays are not supported)");
  }
  if (fortran.kind != DictValue::Kind::kBool) {
    fail(ErrorCode::kFormat, file, ".npy 'fortran_order' is not True or False");
  }
  if (shape.kind != DictValue::Kind::kTuple) {
    fail(ErrorCode::kFormat, file, ".npy 'shape' is not a tuple");
  }
  if (fortran.flag) {
    fail(ErrorCode::kFormat, file,
         ".npy array is in Fortran order; save it in C order (numpy.ascontiguousarray)");
  }
  const auto type = type_of(descr.text);
  if (!type) {
    if (!descr.text.empty() && descr.text[0] == '>') {
      fail(ErrorCode::kFormat, file,
           ".npy dtype '" + descr.text + "' is big-endian; only little-endian data is supported");
    }
    fail(ErrorCode::kFormat, file,
         ".npy dtype '" + descr.text + "' is not supported (use <f8, <f4, |u1, <u2 or <i2)");
  }
  NpyHeader header;
  header.type = type->type;
  header.item_size = type->size;
  header.shape = shape.items;
  header.element_count = 1;
  for (const std::size_t dim : header.shape) {
    if (dim != 0 && header.element_count > std::numeric_limits<std::size_t>::max() / dim / 8) {
      fail(ErrorCode::kTooLarge, file, ".npy shape is absurdly large");
    }
    header.element_count *= dim;
  }
  return header;
}

std::string format_npy_header_f8(const std::vector<std::size_t>& shape) {
  std::string dims;
  for (const std::size_t d : shape) dims += std::to_string(d) + ", ";
  if (shape.size() > 1) dims.resize(dims.size() - 2);  // Python writes (3,) but (3, 4)
  if (shape.size() == 1) dims.resize(dims.size() - 1);
  std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + dims + "), }";
  // Version 1.0 stores the header length in 2 bytes; longer headers need version 2.0 (4 bytes).
  const bool v2 = dict.size() + 1 + 10 > 65535;
  const std::size_t prefix = v2 ? 12 : 10;
  // Pad with spaces and end with '\n' so the data starts on a 64-byte boundary, as numpy does.
  const std::size_t total = (prefix + dict.size() + 1 + 63) / 64 * 64;
  dict.append(total - prefix - dict.size() - 1, ' ');
  dict.push_back('\n');
  const std::size_t len = dict.size();
  std::string out = "\x93NUMPY";
  out.push_back(static_cast<char>(v2 ? 2 : 1));
  out.push_back('\0');
  out.push_back(static_cast<char>(len & 0xff));
  out.push_back(static_cast<char>((len >> 8) & 0xff));
  if (v2) {
    out.push_back(static_cast<char>((len >> 16) & 0xff));
    out.push_back(static_cast<char>((len >> 24) & 0xff));
  }
  return out + dict;
}

}  // namespace ghpf::io::detail
