#include "rotordrop/analysis/JsonReader.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace rotordrop {

bool JsonValue::asBool() const {
  if (kind_ != Kind::Bool) throw std::runtime_error("JSON value is not a boolean");
  return bool_;
}
double JsonValue::asNumber() const {
  if (kind_ == Kind::Null) return std::numeric_limits<double>::quiet_NaN();
  if (kind_ != Kind::Number) throw std::runtime_error("JSON value is not a number");
  return number_;
}
const std::string& JsonValue::asString() const {
  if (kind_ != Kind::String) throw std::runtime_error("JSON value is not a string");
  return string_;
}
const std::vector<JsonValue>& JsonValue::asArray() const {
  if (kind_ != Kind::Array) throw std::runtime_error("JSON value is not an array");
  return array_;
}
const JsonValue& JsonValue::at(const std::string& name) const {
  if (kind_ != Kind::Object) throw std::runtime_error("JSON value is not an object");
  const auto found = object_->find(name);
  if (found == object_->end()) throw std::runtime_error("missing member '" + name + "'");
  return found->second;
}
bool JsonValue::has(const std::string& name) const {
  return kind_ == Kind::Object && object_->count(name) > 0;
}
JsonValue JsonValue::makeBool(bool flag) {
  JsonValue v;
  v.kind_ = Kind::Bool;
  v.bool_ = flag;
  return v;
}
JsonValue JsonValue::makeNumber(double number) {
  JsonValue v;
  v.kind_ = Kind::Number;
  v.number_ = number;
  return v;
}
JsonValue JsonValue::makeString(std::string text) {
  JsonValue v;
  v.kind_ = Kind::String;
  v.string_ = std::move(text);
  return v;
}
JsonValue JsonValue::makeArray(std::vector<JsonValue> items) {
  JsonValue v;
  v.kind_ = Kind::Array;
  v.array_ = std::move(items);
  return v;
}
JsonValue JsonValue::makeObject(std::map<std::string, JsonValue> members) {
  JsonValue v;
  v.kind_ = Kind::Object;
  v.object_ = std::make_shared<std::map<std::string, JsonValue>>(std::move(members));
  return v;
}

namespace {

class Parser {
 public:
  Parser(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  JsonValue document() {
    JsonValue value = parseValue();
    skipSpace();
    if (pos_ != text_.size()) fail("unexpected text after the JSON value");
    return value;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(source_ + ": offset " + std::to_string(pos_) + ": " + what);
  }
  void skipSpace() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n' ||
                                   text_[pos_] == '\t' || text_[pos_] == '\r'))
      ++pos_;
  }
  bool consume(char c) {
    skipSpace();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!consume(c)) fail(std::string("expected '") + c + "'");
  }
  bool consumeWord(const char* word) {
    const std::string w(word);
    if (text_.compare(pos_, w.size(), w) == 0) {
      pos_ += w.size();
      return true;
    }
    return false;
  }

  JsonValue parseValue() {
    skipSpace();
    if (pos_ >= text_.size()) fail("unexpected end of input");
    const char c = text_[pos_];
    if (c == '{') return parseObject();
    if (c == '[') return parseArray();
    if (c == '"') return JsonValue::makeString(parseString());
    if (consumeWord("true")) return JsonValue::makeBool(true);
    if (consumeWord("false")) return JsonValue::makeBool(false);
    if (consumeWord("null")) return JsonValue::makeNull();
    return parseNumber();
  }

  JsonValue parseObject() {
    expect('{');
    std::map<std::string, JsonValue> members;
    if (consume('}')) return JsonValue::makeObject(std::move(members));
    do {
      skipSpace();
      if (pos_ >= text_.size() || text_[pos_] != '"') fail("expected a member name");
      std::string name = parseString();
      expect(':');
      members[name] = parseValue();
    } while (consume(','));
    expect('}');
    return JsonValue::makeObject(std::move(members));
  }

  JsonValue parseArray() {
    expect('[');
    std::vector<JsonValue> items;
    if (consume(']')) return JsonValue::makeArray(std::move(items));
    do items.push_back(parseValue());
    while (consume(','));
    expect(']');
    return JsonValue::makeArray(std::move(items));
  }

  std::string parseString() {
    ++pos_;  // opening quote
    std::string out;
    while (true) {
      if (pos_ >= text_.size()) fail("unterminated string");
      const char c = text_[pos_++];
      if (c == '"') return out;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= text_.size()) fail("unterminated escape");
      const char e = text_[pos_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case 'r': out += '\r'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'u': {
          if (pos_ + 4 > text_.size()) fail("truncated \\u escape");
          const unsigned code = std::stoul(text_.substr(pos_, 4), nullptr, 16);
          pos_ += 4;
          // UTF-8 encoding of a basic-plane code point (no surrogate pairs:
          // our writer only escapes control characters).
          if (code < 0x80) {
            out += static_cast<char>(code);
          } else if (code < 0x800) {
            out += static_cast<char>(0xC0 | (code >> 6));
            out += static_cast<char>(0x80 | (code & 0x3F));
          } else {
            out += static_cast<char>(0xE0 | (code >> 12));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
          }
          break;
        }
        default: fail(std::string("unknown escape '\\") + e + "'");
      }
    }
  }

  JsonValue parseNumber() {
    const char* begin = text_.c_str() + pos_;
    char* end = nullptr;
    const double number = std::strtod(begin, &end);
    if (end == begin) fail("expected a JSON value");
    pos_ += static_cast<std::size_t>(end - begin);
    return JsonValue::makeNumber(number);
  }

  const std::string& text_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

}  // namespace

JsonValue parseJson(const std::string& text, const std::string& source_name) {
  return Parser(text, source_name).document();
}

}  // namespace rotordrop
