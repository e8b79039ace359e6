#pragma once
// A parsed Apple XML property list (the format of InVesalius' main.plist): dict, array,
// string, integer, real, true/false, date (kept as a string).
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace voxlab {

struct PlistValue {
  enum class Kind { String, Integer, Real, Boolean, Array, Dict };
  Kind kind = Kind::String;
  std::string text;   // String (and Date)
  double number = 0;  // Integer, Real, Boolean (0/1)
  std::vector<PlistValue> items;             // Array
  std::map<std::string, PlistValue> entries; // Dict

  const PlistValue* get(const std::string& key) const; // Dict lookup, nullptr if absent
  bool isNumber() const { return kind == Kind::Integer || kind == Kind::Real; }
};

// Parses the document's top-level value; returns false with a reason in `error`.
bool parsePropertyList(const std::string& xml, PlistValue& root, std::string& error);

} // namespace voxlab
