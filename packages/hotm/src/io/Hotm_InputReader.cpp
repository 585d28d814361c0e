#include "io/Hotm_InputReader.hpp"

#include <Teuchos_StringInputSource.hpp>
#include <Teuchos_XMLObject.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <map>
#include <climits>
#include <cstdlib>

#include <fstream>
#include <sstream>

#include "core/Hotm_Error.hpp"
#include "parallel/Hotm_Collective.hpp"

namespace hotm {

namespace {
// Teuchos' messages carry the throwing source file and line; keep the part a user can act on.
std::string cleanTeuchosMessage(const std::string& m) {
  std::istringstream is(m);
  std::string line, out;
  while (std::getline(is, line)) {
    if (line.find(".cpp:") != std::string::npos || line.find(".hpp:") != std::string::npos) continue;
    if (line.find("Throw number") != std::string::npos || line.find("Throw test") != std::string::npos) continue;
    if (line.empty()) continue;
    if (!out.empty()) out += " ";
    out += line;
  }
  return out.empty() ? m : out;
}
// Teuchos converts values with stream extraction and silently turns "eight thousand" into 0 and an int that
// overflows into -1: check each literal strictly before Teuchos sees it.
bool strictDouble(const std::string& s) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  while (end && (*end == ' ' || *end == '\t')) ++end;
  return end && *end == '\0' && s.find_first_not_of(" \t") != std::string::npos && errno != ERANGE;
}

bool strictInt(const std::string& s) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  while (end && (*end == ' ' || *end == '\t')) ++end;
  return end && *end == '\0' && errno != ERANGE && v >= INT_MIN && v <= INT_MAX;
}

std::vector<std::string> splitArray(const std::string& v, bool& ok) {
  std::vector<std::string> out;
  const std::size_t a = v.find_first_not_of(" \t"), b = v.find_last_not_of(" \t");
  ok = a != std::string::npos && v[a] == '{' && v[b] == '}';
  if (!ok) return out;
  const std::string inner = v.substr(a + 1, b - a - 1);
  if (inner.find_first_not_of(" \t") == std::string::npos) return out;
  std::size_t start = 0;
  while (true) {
    const std::size_t c = inner.find(',', start);
    std::string item = inner.substr(start, c == std::string::npos ? std::string::npos : c - start);
    const std::size_t i0 = item.find_first_not_of(" \t"), i1 = item.find_last_not_of(" \t");
    out.push_back(i0 == std::string::npos ? std::string() : item.substr(i0, i1 - i0 + 1));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return out;
}

// No SI parameter of HOTM comes near this magnitude (the largest, volumetric power densities, are ~1e20 W/m^3):
// a larger number is a typo in the exponent, and would overflow the products the solvers form.
constexpr double kPlausibleMagnitude = 1e30;

std::string shortText(const std::string& v) { return v.size() > 40 ? v.substr(0, 40) + "..." : v; }

void checkMagnitude(const std::string& literal, const InputContext& ctx, const std::string& name, const std::string& what) {
  const double v = std::strtod(literal.c_str(), nullptr);
  if (std::isfinite(v) && std::fabs(v) > kPlausibleMagnitude)
    throw InputError(ctx, name, what + shortText(literal) + " is implausibly large for an SI quantity",
                     "a magnitude of at most " + numberText(kPlausibleMagnitude) + " (the input is in SI units)");
}

void checkLiterals(const Teuchos::XMLObject& xml, const InputContext& ctx) {
  // Teuchos keeps the last of two entries with one name (or merges two sublists): refuse both, naming the list.
  std::map<std::string, int> seen;
  for (int i = 0; i < xml.numChildren(); ++i) {
    const Teuchos::XMLObject& c = xml.getChild(i);
    if ((c.getTag() != "ParameterList" && c.getTag() != "Parameter") || !c.hasAttribute("name")) continue;
    const int n = ++seen[c.getAttribute("name")];
    if (n == 2)
      throw InputError(ctx, c.getAttribute("name"),
                       std::string("the ") + (c.getTag() == "Parameter" ? "parameter" : "sublist") +
                           " is given more than once in this list (Teuchos would keep one silently)",
                       "each parameter and sublist once per list");
  }
  for (int i = 0; i < xml.numChildren(); ++i) {
    const Teuchos::XMLObject& c = xml.getChild(i);
    const std::string name = c.hasAttribute("name") ? c.getAttribute("name") : std::string("(unnamed)");
    if (c.getTag() == "ParameterList") {
      checkLiterals(c, ctx.child(name));
      continue;
    }
    if (c.getTag() != "Parameter" || !c.hasAttribute("type") || !c.hasAttribute("value")) continue;
    const std::string type = c.getAttribute("type"), value = c.getAttribute("value");
    if (type == "double" && !strictDouble(value))
      throw InputError(ctx, name, "value '" + value + "' is not a number", "a decimal number such as 8000, 0.5 or 1.5e-3");
    if (type == "double") checkMagnitude(value, ctx, name, "value ");
    if ((type == "int" || type == "long long") && !strictInt(value))
      throw InputError(ctx, name, "value '" + value + "' is not an integer that fits in 32 bits",
                       "an integer between " + std::to_string(INT_MIN) + " and " + std::to_string(INT_MAX));
    if (type == "bool" && value != "true" && value != "false" && value != "True" && value != "False" && value != "1" &&
        value != "0")
      throw InputError(ctx, name, "value '" + value + "' is not a bool", "true or false");
    if (type == "Array(double)" || type == "Array(int)") {
      bool ok = false;
      const auto items = splitArray(value, ok);
      if (!ok)
        throw InputError(ctx, name, "value '" + value + "' is not an array", "a braced, comma-separated list such as {0, 1e-3, 2.5}");
      for (std::size_t k = 0; k < items.size(); ++k) {
        const std::string& it = items[k];
        if (!(type == "Array(double)" ? strictDouble(it) : strictInt(it)))
          throw InputError(ctx, name, "array entry '" + it + "' is not a number", "a braced, comma-separated list such as {0, 1e-3, 2.5}");
        // Teuchos reads 'nan' and 'inf' in an array as 0 (the schema's finiteness test would never see them).
        if (type == "Array(double)" && !std::isfinite(std::strtod(it.c_str(), nullptr)))
          throw InputError(ctx, name, "array entry " + std::to_string(k) + " ('" + it + "') is not a finite number",
                           "finite numbers in every entry");
        if (type == "Array(double)") checkMagnitude(it, ctx, name, "array entry " + std::to_string(k) + " = ");
      }
    }
  }
}

// The deepest nesting of elements, counted on the text before the (recursive) XML parser sees it: 10,000 levels
// overflow its stack. Comments, declarations and quoted attribute values are skipped; stops counting past limit.
int nestingDepth(const std::string& t, int limit) {
  int depth = 0, deepest = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] != '<') continue;
    if (t.compare(i, 4, "<!--") == 0) {
      const std::size_t e = t.find("-->", i + 4);
      if (e == std::string::npos) break;
      i = e + 2;
      continue;
    }
    if (i + 1 < t.size() && (t[i + 1] == '?' || t[i + 1] == '!')) continue;
    const bool closing = i + 1 < t.size() && t[i + 1] == '/';
    char quote = 0;
    std::size_t j = i + 1;
    for (; j < t.size(); ++j) {
      if (quote) {
        if (t[j] == quote) quote = 0;
      } else if (t[j] == '"' || t[j] == '\'') {
        quote = t[j];
      } else if (t[j] == '>') {
        break;
      }
    }
    if (j >= t.size()) break;  // unterminated: the parser reports it
    if (closing) --depth;
    else if (t[j - 1] != '/') deepest = std::max(deepest, ++depth);
    if (deepest > limit) break;
    i = j;
  }
  return deepest;
}
}  // namespace

Teuchos::RCP<Teuchos::ParameterList> parseInputText(const std::string& textIn, const std::string& path) {
  // A UTF-8 byte-order mark (what some editors write first) is not part of the XML.
  const std::string text = textIn.compare(0, 3, "\xEF\xBB\xBF") == 0 ? textIn.substr(3) : textIn;
  std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos)
    throw Error(ExitCode::Input, formatFileError("input", path, "the file is empty",
                                                 "a Teuchos XML <ParameterList name=\"HOTM\"> ... </ParameterList>"));
  if (text[first] != '<')
    throw Error(ExitCode::Input, formatFileError("input", path, "not an XML file (the first character is '" +
                                                                    std::string(1, text[first]) + "')",
                                                 "a Teuchos XML <ParameterList name=\"HOTM\"> ... </ParameterList>"));
  constexpr int kMaxDepth = 32;  // HOTM's own inputs nest at most 5 lists deep
  const int depth = nestingDepth(text, kMaxDepth);
  if (depth > kMaxDepth)
    throw Error(ExitCode::Input, formatFileError("input", path, "the XML nests more than " + std::to_string(kMaxDepth) +
                                                                    " elements deep",
                                                 "at most " + std::to_string(kMaxDepth) + " nested <ParameterList> levels"));
  try {
    Teuchos::StringInputSource src(text);
    const Teuchos::XMLObject xml = src.getObject();
    if (xml.getTag() != "ParameterList")
      throw Error(ExitCode::Input, formatFileError("input", path, "the root element is <" + xml.getTag() + ">, not <ParameterList>",
                                                   "a Teuchos XML <ParameterList name=\"HOTM\"> ... </ParameterList>"));
    checkLiterals(xml, InputContext{path, {"HOTM"}});
    return Teuchos::getParametersFromXmlString(text);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(ExitCode::Input,
                formatFileError("input", path, "cannot parse the XML: " + cleanTeuchosMessage(e.what()),
                                "well-formed XML holding one <ParameterList>, with <Parameter name=... type=... "
                                "value=.../> entries of type double, int, bool, string, Array(double), Array(string)"));
  }
}

Teuchos::RCP<Teuchos::ParameterList> readInputFile(const std::string& path, const Teuchos::Comm<int>& comm,
                                                   std::string* textOut) {
  std::string text, problem;
  if (comm.getRank() == 0) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      problem = "cannot open the file (it does not exist or is not readable)";
    } else {
      std::ostringstream os;
      os << in.rdbuf();
      text = os.str();
      if (in.bad()) problem = "error while reading the file";
    }
  }
  broadcastString(comm, problem);
  if (!problem.empty())
    throw Error(ExitCode::Input, formatFileError("input", path, problem, "the path of a readable XML input file"));
  broadcastString(comm, text);
  if (textOut) *textOut = text;
  return parseInputText(text, path);
}

}  // namespace hotm
