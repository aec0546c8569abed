#pragma once
// A minimal JSON reader, enough to read back the summary.json that
// writeRunSummaryJson wrote (the project has no JSON library). Numbers are
// doubles; null reads as NaN where a number is asked for.

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rotordrop {

/// A parsed JSON value: null, bool, number, string, array or object.
class JsonValue {
 public:
  enum class Kind { Null, Bool, Number, String, Array, Object };

  Kind kind() const { return kind_; }
  bool isNull() const { return kind_ == Kind::Null; }
  /// Typed access; throws std::runtime_error naming the expected kind.
  bool asBool() const;
  double asNumber() const;  // null -> NaN
  const std::string& asString() const;
  const std::vector<JsonValue>& asArray() const;
  /// Member of an object; throws std::runtime_error "missing member 'name'".
  const JsonValue& at(const std::string& name) const;
  bool has(const std::string& name) const;

  static JsonValue makeNull() { return JsonValue(); }
  static JsonValue makeBool(bool flag);
  static JsonValue makeNumber(double number);
  static JsonValue makeString(std::string text);
  static JsonValue makeArray(std::vector<JsonValue> items);
  static JsonValue makeObject(std::map<std::string, JsonValue> members);

 private:
  Kind kind_ = Kind::Null;
  bool bool_ = false;
  double number_ = 0;
  std::string string_;
  std::vector<JsonValue> array_;
  std::shared_ptr<std::map<std::string, JsonValue>> object_;
};

/// Parses one JSON document; throws std::runtime_error "source: offset N: ..."
/// on malformed input.
JsonValue parseJson(const std::string& text, const std::string& source_name);

}  // namespace rotordrop
