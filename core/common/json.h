#pragma once
// A small JSON value: the CLI's stdout summaries, result.json, capture sidecars and model files
// all go through it. Objects keep insertion order so output files read in a stable, documented
// order. Non-finite numbers are written as null (JSON has no NaN / inf).
#include <cstdint>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fabricqa {

class Json {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  using Array = std::vector<Json>;
  using Object = std::vector<std::pair<std::string, Json>>;

  Json() = default;
  Json(std::nullptr_t) {}
  Json(bool b) : type_(Type::kBool), bool_(b) {}
  Json(int v) : type_(Type::kNumber), number_(v) {}
  Json(long v) : type_(Type::kNumber), number_(static_cast<double>(v)) {}
  Json(long long v) : type_(Type::kNumber), number_(static_cast<double>(v)) {}
  Json(unsigned v) : type_(Type::kNumber), number_(v) {}
  Json(unsigned long v) : type_(Type::kNumber), number_(static_cast<double>(v)) {}
  Json(unsigned long long v) : type_(Type::kNumber), number_(static_cast<double>(v)) {}
  Json(double v) : type_(Type::kNumber), number_(v) {}
  Json(float v) : type_(Type::kNumber), number_(v) {}
  Json(const char* s) : type_(Type::kString), string_(s) {}
  Json(std::string s) : type_(Type::kString), string_(std::move(s)) {}
  Json(Array a) : type_(Type::kArray), array_(std::move(a)) {}
  template <typename T>
  Json(const std::vector<T>& values) : type_(Type::kArray) {
    for (const auto& v : values) array_.emplace_back(v);
  }

  static Json MakeObject() { Json j; j.type_ = Type::kObject; return j; }
  static Json MakeArray() { Json j; j.type_ = Type::kArray; return j; }
  static Json Parse(const std::string& text);   // throws Error(kBadInput) with position
  static Json ReadFile(const std::string& path);  // throws Error(kBadInput) naming the file

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::kNull; }
  bool is_object() const { return type_ == Type::kObject; }
  bool is_array() const { return type_ == Type::kArray; }
  bool is_number() const { return type_ == Type::kNumber; }
  bool is_string() const { return type_ == Type::kString; }
  bool is_bool() const { return type_ == Type::kBool; }

  // Accessors throw Error(kBadInput) on a type mismatch, naming the expected type.
  double AsDouble() const;
  int AsInt() const;
  bool AsBool() const;
  const std::string& AsString() const;
  const Array& AsArray() const;
  const Object& AsObject() const;

  // Object access. operator[] inserts (turning null into an object); At/Find do not.
  Json& operator[](const std::string& key);
  const Json& At(const std::string& key) const;  // throws naming the missing key
  const Json* Find(const std::string& key) const;
  bool Contains(const std::string& key) const { return Find(key) != nullptr; }
  double GetDouble(const std::string& key, double fallback) const;
  std::string GetString(const std::string& key, const std::string& fallback) const;

  // Array access.
  void PushBack(Json value);
  std::size_t size() const;
  const Json& operator[](std::size_t i) const;

  // indent < 0: one line. Otherwise pretty-printed with that many spaces per level.
  std::string Dump(int indent = -1) const;

 private:
  void DumpTo(std::string& out, int indent, int depth) const;

  Type type_ = Type::kNull;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  Array array_;
  Object object_;
};

}  // namespace fabricqa
