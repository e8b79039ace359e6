#include "io/PropertyList.h"

#include <cstdlib>
#include <sstream>

#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

namespace voxlab {

namespace {
// A hostile file could nest deep enough to exhaust the stack or memory: the parser counts the
// depth as it reads, keeps no element below the limit and stops reading at the next block.
constexpr int kMaxDepth = 64;

class BoundedDepthParser : public vtkXMLDataParser {
public:
  static BoundedDepthParser* New();
  vtkTypeMacro(BoundedDepthParser, vtkXMLDataParser)
  bool tooDeep() const { return tooDeep_; }

protected:
  BoundedDepthParser() = default;
  void StartElement(const char* name, const char** atts) override {
    if (++depth_ > kMaxDepth + 1) { // + 1: the <plist> element itself
      tooDeep_ = true;
      return;
    }
    vtkXMLDataParser::StartElement(name, atts);
  }
  void EndElement(const char* name) override {
    if (depth_-- > kMaxDepth + 1) return; // never opened in the tree
    vtkXMLDataParser::EndElement(name);
  }
  int ParsingComplete() override { return tooDeep_ || vtkXMLDataParser::ParsingComplete(); }

private:
  int depth_ = 0;
  bool tooDeep_ = false;
};
vtkStandardNewMacro(BoundedDepthParser);
} // namespace

const PlistValue* PlistValue::get(const std::string& key) const {
  if (kind != Kind::Dict) return nullptr;
  const auto it = entries.find(key);
  return it == entries.end() ? nullptr : &it->second;
}

namespace {

// Keeps expat's message instead of letting vtkErrorMacro print it to stderr.
class CaptureError : public vtkCommand {
public:
  static CaptureError* New() { return new CaptureError; }
  void Execute(vtkObject*, unsigned long, void* callData) override {
    std::string text = callData ? static_cast<const char*>(callData) : "XML parse error";
    // vtkErrorMacro prefixes "ERROR: In file, line N\nClass (0x...): "; only the reason matters.
    const std::size_t start = text.find("): ");
    if (start != std::string::npos) text = text.substr(start + 3);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    if (message.empty()) message = text;
  }
  std::string message;
};

std::string trimmed(const char* s) {
  std::string t = s ? s : "";
  const std::size_t b = t.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return t.substr(b, t.find_last_not_of(" \t\r\n") - b + 1);
}

bool convert(vtkXMLDataElement* e, PlistValue& out, std::string& error, int depth) {
  if (depth > kMaxDepth) { // the parser already stopped deeper files; this guards the recursion
    error = "property list nested too deeply";
    return false;
  }
  const std::string tag = e->GetName() ? e->GetName() : "";
  out = PlistValue();
  if (tag == "string" || tag == "date" || tag == "data") {
    out.kind = PlistValue::Kind::String;
    out.text = e->GetCharacterData() ? e->GetCharacterData() : "";
    if (tag != "string") out.text = trimmed(out.text.c_str());
    return true;
  }
  if (tag == "integer" || tag == "real") {
    out.kind = tag == "integer" ? PlistValue::Kind::Integer : PlistValue::Kind::Real;
    const std::string t = trimmed(e->GetCharacterData());
    char* end = nullptr;
    out.number = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0') {
      error = "<" + tag + "> holds '" + t + "', not a number";
      return false;
    }
    return true;
  }
  if (tag == "true" || tag == "false") {
    out.kind = PlistValue::Kind::Boolean;
    out.number = tag == "true" ? 1 : 0;
    return true;
  }
  if (tag == "array") {
    out.kind = PlistValue::Kind::Array;
    for (int i = 0; i < e->GetNumberOfNestedElements(); ++i) {
      out.items.emplace_back();
      if (!convert(e->GetNestedElement(i), out.items.back(), error, depth + 1)) return false;
    }
    return true;
  }
  if (tag == "dict") {
    out.kind = PlistValue::Kind::Dict;
    const int n = e->GetNumberOfNestedElements();
    for (int i = 0; i < n; i += 2) {
      vtkXMLDataElement* key = e->GetNestedElement(i);
      if (std::string(key->GetName()) != "key") {
        error = std::string("<dict> holds <") + key->GetName() + "> where a <key> belongs";
        return false;
      }
      const std::string name = key->GetCharacterData() ? key->GetCharacterData() : "";
      if (i + 1 >= n) {
        error = "<dict> key '" + name + "' has no value";
        return false;
      }
      if (!convert(e->GetNestedElement(i + 1), out.entries[name], error, depth + 1)) return false;
    }
    return true;
  }
  error = "unknown property list element <" + tag + ">";
  return false;
}

} // namespace

bool parsePropertyList(const std::string& xml, PlistValue& root, std::string& error) {
  error.clear();
  root = PlistValue();
  std::istringstream stream(xml);
  vtkNew<BoundedDepthParser> parser;
  vtkNew<CaptureError> capture;
  parser->AddObserver(vtkCommand::ErrorEvent, capture);
  parser->SetStream(&stream);
  parser->SetIgnoreCharacterData(0); // plist values live in the text, not in attributes
  const int parsed = parser->Parse();
  if (parser->tooDeep()) {
    error = "property list nested too deeply (more than " + std::to_string(kMaxDepth) + " levels)";
    return false;
  }
  if (!parsed || !parser->GetRootElement()) {
    error = capture->message.empty() ? "not an XML document" : capture->message;
    return false;
  }
  vtkXMLDataElement* top = parser->GetRootElement();
  if (std::string(top->GetName()) != "plist") {
    error = std::string("root element is <") + top->GetName() + ">, not <plist>";
    return false;
  }
  if (top->GetNumberOfNestedElements() != 1) {
    error = "<plist> must hold exactly one value";
    return false;
  }
  return convert(top->GetNestedElement(0), root, error, 0);
}

} // namespace voxlab
