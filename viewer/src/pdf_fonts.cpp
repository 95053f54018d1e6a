#include "pdf_fonts.hpp"

#include <qpdf/QPDF.hh>
#include <qpdf/QPDFObjectHandle.hh>

#include <array>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace mot3d::viewer::detail {
namespace {

struct Substitute {
  const char* base14;
  const char* urw;  // file stem in fonts-urw-base35
  bool serif;
};

// The URW names are those of fonts-urw-base35 (Ghostscript's own substitutes).
constexpr Substitute kSubstitutes[] = {
    {"Helvetica", "NimbusSans-Regular", false},       {"Helvetica-Bold", "NimbusSans-Bold", false},
    {"Helvetica-Oblique", "NimbusSans-Italic", false}, {"Helvetica-BoldOblique", "NimbusSans-BoldItalic", false},
    {"Times-Roman", "NimbusRoman-Regular", true},      {"Times-Bold", "NimbusRoman-Bold", true},
    {"Times-Italic", "NimbusRoman-Italic", true},      {"Times-BoldItalic", "NimbusRoman-BoldItalic", true},
    {"Courier", "NimbusMonoPS-Regular", true},         {"Courier-Bold", "NimbusMonoPS-Bold", true},
    {"Courier-Oblique", "NimbusMonoPS-Italic", true},  {"Courier-BoldOblique", "NimbusMonoPS-BoldItalic", true},
};

// Glyph names of MacRomanEncoding (PDF 1.7, annex D), codes 32..255: the encoding GL2PS
// writes. Codes 128..255 only appear if a label has non-ASCII bytes.
constexpr int kFirstChar = 32, kLastChar = 255;
constexpr const char* kMacRoman[] = {
    "space", "exclam", "quotedbl", "numbersign", "dollar", "percent", "ampersand", "quotesingle",
    "parenleft", "parenright", "asterisk", "plus", "comma", "hyphen", "period", "slash",
    "zero", "one", "two", "three", "four", "five", "six", "seven",
    "eight", "nine", "colon", "semicolon", "less", "equal", "greater", "question",
    "at", "A", "B", "C", "D", "E", "F", "G", "H", "I", "J", "K", "L", "M", "N", "O",
    "P", "Q", "R", "S", "T", "U", "V", "W", "X", "Y", "Z", "bracketleft", "backslash", "bracketright", "asciicircum", "underscore",
    "grave", "a", "b", "c", "d", "e", "f", "g", "h", "i", "j", "k", "l", "m", "n", "o",
    "p", "q", "r", "s", "t", "u", "v", "w", "x", "y", "z", "braceleft", "bar", "braceright", "asciitilde", nullptr,
    "Adieresis", "Aring", "Ccedilla", "Eacute", "Ntilde", "Odieresis", "Udieresis", "aacute",
    "agrave", "acircumflex", "adieresis", "atilde", "aring", "ccedilla", "eacute", "egrave",
    "ecircumflex", "edieresis", "iacute", "igrave", "icircumflex", "idieresis", "ntilde", "oacute",
    "ograve", "ocircumflex", "odieresis", "otilde", "uacute", "ugrave", "ucircumflex", "udieresis",
    "dagger", "degree", "cent", "sterling", "section", "bullet", "paragraph", "germandbls",
    "registered", "copyright", "trademark", "acute", "dieresis", "notequal", "AE", "Oslash",
    "infinity", "plusminus", "lessequal", "greaterequal", "yen", "mu", "partialdiff", "summation",
    "product", "pi", "integral", "ordfeminine", "ordmasculine", "Omega", "ae", "oslash",
    "questiondown", "exclamdown", "logicalnot", "radical", "florin", "approxequal", "Delta", "guillemotleft",
    "guillemotright", "ellipsis", "space", "Agrave", "Atilde", "Otilde", "OE", "oe",
    "endash", "emdash", "quotedblleft", "quotedblright", "quoteleft", "quoteright", "divide", "lozenge",
    "ydieresis", "Ydieresis", "fraction", "currency", "guilsinglleft", "guilsinglright", "fi", "fl",
    "daggerdbl", "periodcentered", "quotesinglbase", "quotedblbase", "perthousand", "Acircumflex", "Ecircumflex", "Aacute",
    "Edieresis", "Egrave", "Iacute", "Icircumflex", "Idieresis", "Igrave", "Oacute", "Ocircumflex",
    "apple", "Ograve", "Uacute", "Ucircumflex", "Ugrave", "dotlessi", "circumflex", "tilde",
    "macron", "breve", "dotaccent", "ring", "cedilla", "hungarumlaut", "ogonek", "caron",
};
static_assert(std::size(kMacRoman) == kLastChar - kFirstChar + 1);

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read font file " + path + " (Debian package fonts-urw-base35)");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Glyph {
  int width = 0;
  std::array<double, 4> box{};
};

struct Metrics {
  std::string font_name, weight;
  double italic_angle = 0, cap_height = 0, x_height = 0;
  bool fixed_pitch = false;
  std::array<double, 4> bbox{};
  std::map<std::string, Glyph> glyphs;
};

Metrics read_afm(const std::string& path) {
  std::istringstream in(read_file(path));
  Metrics m;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string key;
    l >> key;
    if (key == "FontName") l >> m.font_name;
    else if (key == "Weight") l >> m.weight;
    else if (key == "ItalicAngle") l >> m.italic_angle;
    else if (key == "IsFixedPitch") { std::string v; l >> v; m.fixed_pitch = v == "true"; }
    else if (key == "FontBBox") l >> m.bbox[0] >> m.bbox[1] >> m.bbox[2] >> m.bbox[3];
    else if (key == "CapHeight") l >> m.cap_height;
    else if (key == "XHeight") l >> m.x_height;
    else if (key == "C") {  // C code ; WX width ; N name ; B llx lly urx ury ;
      Glyph g;
      std::string name, item;
      while (std::getline(l, item, ';')) {
        std::istringstream f(item);
        std::string k;
        f >> k;
        if (k == "WX") f >> g.width;
        else if (k == "N") f >> name;
        else if (k == "B") f >> g.box[0] >> g.box[1] >> g.box[2] >> g.box[3];
      }
      if (!name.empty()) m.glyphs[name] = g;
    }
  }
  if (m.font_name.empty() || m.glyphs.empty()) throw std::runtime_error(path + ": not an AFM font metrics file");
  return m;
}

QPDFObjectHandle real_array(const std::array<double, 4>& v) {
  QPDFObjectHandle a = QPDFObjectHandle::newArray();
  for (double x : v) a.appendItem(QPDFObjectHandle::newReal(x, 0));
  return a;
}

// One font file: its program, descriptor and MacRoman widths, shared by every font
// dictionary GL2PS writes for it (one per text string).
struct Embedded {
  std::string font_name;
  QPDFObjectHandle descriptor, widths;
};

Embedded embed(QPDF& pdf, const Substitute& s, const std::string& otf_dir, const std::string& afm_dir) {
  const Metrics m = read_afm(afm_dir + "/" + s.urw + ".afm");
  // The OpenType (CFF) program, not the Type 1 one: same glyphs, 61 KB instead of 103 KB
  // once compressed (NimbusSans-Regular), since Type 1's eexec encryption defeats Flate.
  const std::string otf_path = otf_dir + "/" + s.urw + ".otf";
  const std::string program = read_file(otf_path);
  if (program.compare(0, 4, "OTTO") != 0) throw std::runtime_error(otf_path + ": not an OpenType CFF font");
  QPDFObjectHandle file = QPDFObjectHandle::newStream(&pdf, program);
  file.getDict().replaceKey("/Subtype", QPDFObjectHandle::newName("/OpenType"));

  // The URW metrics give no Ascender/Descender (0) nor stem widths: the ascent and descent
  // are taken from the glyphs that define them (d, p), StemV from the weight (it only
  // guides viewers that synthesise a substitute, which an embedded font does not need).
  auto glyph = [&](const char* n) { auto it = m.glyphs.find(n); return it == m.glyphs.end() ? Glyph{} : it->second; };
  const int flags = (m.fixed_pitch ? 1 : 0) | (s.serif ? 2 : 0) | 32 /* nonsymbolic */ | (m.italic_angle != 0 ? 64 : 0);
  QPDFObjectHandle d = QPDFObjectHandle::newDictionary();
  d.replaceKey("/Type", QPDFObjectHandle::newName("/FontDescriptor"));
  d.replaceKey("/FontName", QPDFObjectHandle::newName("/" + m.font_name));
  d.replaceKey("/Flags", QPDFObjectHandle::newInteger(flags));
  d.replaceKey("/FontBBox", real_array(m.bbox));
  d.replaceKey("/ItalicAngle", QPDFObjectHandle::newReal(m.italic_angle, 1));
  d.replaceKey("/Ascent", QPDFObjectHandle::newReal(glyph("d").box[3], 0));
  d.replaceKey("/Descent", QPDFObjectHandle::newReal(glyph("p").box[1], 0));
  d.replaceKey("/CapHeight", QPDFObjectHandle::newReal(m.cap_height, 0));
  d.replaceKey("/XHeight", QPDFObjectHandle::newReal(m.x_height, 0));
  d.replaceKey("/StemV", QPDFObjectHandle::newInteger(m.weight == "Bold" ? 140 : 80));
  d.replaceKey("/FontFile3", file);  // PDF 1.6: OpenType

  QPDFObjectHandle widths = QPDFObjectHandle::newArray();
  for (const char* name : kMacRoman) widths.appendItem(QPDFObjectHandle::newInteger(name ? glyph(name).width : 0));
  return {m.font_name, pdf.makeIndirectObject(d), pdf.makeIndirectObject(widths)};
}

}  // namespace

void embed_base14_fonts(QPDF& pdf, const std::string& otf_dir, const std::string& afm_dir) {
  std::map<std::string, Embedded> done;  // by base-14 name
  for (QPDFObjectHandle font : pdf.getAllObjects()) {
    if (!font.isDictionary() || !font.getKey("/Type").isNameAndEquals("/Font") ||
        !font.getKey("/Subtype").isNameAndEquals("/Type1") || font.hasKey("/FontDescriptor") ||
        !font.getKey("/BaseFont").isName())
      continue;
    const std::string base = font.getKey("/BaseFont").getName().substr(1);
    const Substitute* s = nullptr;
    for (const auto& c : kSubstitutes)
      if (base == c.base14) s = &c;
    if (!s) continue;  // Symbol, ZapfDingbats: GL2PS does not use them
    // The widths are laid out for MacRomanEncoding, the only one GL2PS writes.
    if (!font.getKey("/Encoding").isNameAndEquals("/MacRomanEncoding"))
      throw std::runtime_error("font " + base + ": only MacRomanEncoding is embedded, not " + font.getKey("/Encoding").unparse());
    auto it = done.find(base);
    if (it == done.end()) it = done.emplace(base, embed(pdf, *s, otf_dir, afm_dir)).first;
    font.replaceKey("/BaseFont", QPDFObjectHandle::newName("/" + it->second.font_name));
    font.replaceKey("/FirstChar", QPDFObjectHandle::newInteger(kFirstChar));
    font.replaceKey("/LastChar", QPDFObjectHandle::newInteger(kLastChar));
    font.replaceKey("/Widths", it->second.widths);
    font.replaceKey("/FontDescriptor", it->second.descriptor);
  }
}

}  // namespace mot3d::viewer::detail
