#pragma once
// A small streaming JSON writer for summaries and reports (no JSON library is
// among the project's dependencies). Numbers that are not finite are written
// as null, which JSON can represent and readers understand.

#include <ostream>
#include <string>
#include <vector>

namespace rotordrop {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  /// Starts a member of the current object; follow with a value or begin*.
  JsonWriter& key(const std::string& name);
  JsonWriter& value(double number);
  JsonWriter& value(long long number);
  JsonWriter& value(int number) { return value(static_cast<long long>(number)); }
  JsonWriter& value(bool flag);
  JsonWriter& value(const std::string& text);
  JsonWriter& value(const char* text) { return value(std::string(text)); }
  JsonWriter& null();
  /// Shorthand for key(name).value(v).
  template <class T>
  JsonWriter& member(const std::string& name, const T& v) {
    key(name);
    return value(v);
  }

 private:
  void separate();
  void indent();
  std::ostream& out_;
  std::vector<bool> first_in_level_;
  bool after_key_ = false;
};

std::string jsonEscape(const std::string& text);

}  // namespace rotordrop
