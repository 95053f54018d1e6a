#include "mot3d/media/pdf_finish.hpp"

#include "pdf_fonts.hpp"

#include <qpdf/QPDF.hh>
#include <qpdf/QPDFObjectHandle.hh>
#include <qpdf/QPDFPageDocumentHelper.hh>
#include <qpdf/QPDFPageObjectHelper.hh>
#include <qpdf/QPDFWriter.hh>
#include <qpdf/QUtil.hh>

#include <stdexcept>

namespace mot3d::viewer {
namespace {

// Scales the page's content and boxes so the page is width x height points.
void scale_page(QPDF& pdf, QPDFPageObjectHelper& page, double width_points, double height_points) {
  QPDFObjectHandle media = page.getAttribute("/MediaBox", false);
  const QPDFObjectHandle::Rectangle box = media.getArrayAsRectangle();
  const double sx = width_points / (box.urx - box.llx), sy = height_points / (box.ury - box.lly);
  auto scaled = [&](QPDFObjectHandle b) {
    const QPDFObjectHandle::Rectangle r = b.getArrayAsRectangle();
    return QPDFObjectHandle::newFromRectangle({r.llx * sx, r.lly * sy, r.urx * sx, r.ury * sy});
  };
  // Prepended, so it applies to everything GL2PS drew.
  page.addPageContents(QPDFObjectHandle::newStream(&pdf, QUtil::double_to_string(sx, 6) + " 0 0 " +
                                                              QUtil::double_to_string(sy, 6) + " 0 0 cm\n"),
                       true);
  QPDFObjectHandle dict = page.getObjectHandle();
  for (const char* key : {"/CropBox", "/BleedBox", "/TrimBox", "/ArtBox"})
    if (dict.getKey(key).isRectangle()) dict.replaceKey(key, scaled(dict.getKey(key)));
  dict.replaceKey("/MediaBox", scaled(media));
}

}  // namespace

void finish_pdf(const std::string& in_path, const std::string& out_path, const PdfFinish& options) {
  if (in_path == out_path) throw std::invalid_argument("finish_pdf: " + in_path + ": input and output must differ");
  // qpdf's errors (QPDFExc, QPDFSystemError) are runtime_errors that name the file.
  QPDF pdf;
  pdf.processFile(in_path.c_str());
  if (options.page_width_points > 0 && options.page_height_points > 0)
    for (QPDFPageObjectHelper& page : QPDFPageDocumentHelper(pdf).getAllPages())
      scale_page(pdf, page, options.page_width_points, options.page_height_points);
  detail::embed_base14_fonts(pdf, options.otf_dir, options.afm_dir);
  QPDFWriter w(pdf, out_path.c_str());
  w.setStreamDataMode(qpdf_s_compress);  // GL2PS's raster background is written raw
  w.setObjectStreamMode(qpdf_o_generate);
  w.setMinimumPDFVersion("1.6");  // OpenType font programs
  w.setDeterministicID(true);  // the same drawing gives the same bytes
  w.write();
}

}  // namespace mot3d::viewer
