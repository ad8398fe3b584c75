//! `layout.pdf`: one page as wide as the fabric roll (in points, 72 per inch) and as long as the
//! layout, each piece placed as an image at its exact physical size, with its alpha as a soft
//! mask so the roll shows white outside the cut lines. Image samples are the print-resolution
//! rows, PNG-predicted and deflate-compressed (FlateDecode), so the PDF is a file a fabric printer can take.

use crate::layout::Layout;
use crate::print::PdfImage;
use pdf_writer::types::Predictor;
use pdf_writer::{Content, Filter, Finish, Name, Pdf, Rect, Ref};

/// Points per millimetre.
pub const PT_PER_MM: f64 = 72.0 / 25.4;

/// Write the layout PDF. `images[i]` belongs to `layout.placed[i]`.
pub fn layout_pdf(layout: &Layout, images: &[&PdfImage]) -> Vec<u8> {
    let mut pdf = Pdf::new();
    let catalog = Ref::new(1);
    let pages = Ref::new(2);
    let page = Ref::new(3);
    let content_id = Ref::new(4);
    let w_pt = (layout.fabric_width_mm * PT_PER_MM) as f32;
    let h_pt = (layout.length_mm.max(1.0) * PT_PER_MM) as f32;
    pdf.catalog(catalog).pages(pages);
    pdf.pages(pages).kids([page]).count(1);
    let names: Vec<String> = (0..images.len()).map(|i| format!("Im{i}")).collect();
    {
        let mut p = pdf.page(page);
        p.media_box(Rect::new(0.0, 0.0, w_pt, h_pt));
        p.parent(pages);
        p.contents(content_id);
        let mut res = p.resources();
        let mut xo = res.x_objects();
        for (i, n) in names.iter().enumerate() {
            xo.pair(Name(n.as_bytes()), Ref::new(5 + 2 * i as i32));
        }
        xo.finish();
        res.finish();
        p.finish();
    }
    let mut content = Content::new();
    for (i, (img, placed)) in images.iter().zip(&layout.placed).enumerate() {
        let id = Ref::new(5 + 2 * i as i32);
        let mask = Ref::new(6 + 2 * i as i32);
        let (wpx, hpx) = (img.frame.width_px as i32, img.frame.height_px as i32);
        let mut x = pdf.image_xobject(id, &img.rgb_zlib);
        x.filter(Filter::FlateDecode);
        x.width(wpx);
        x.height(hpx);
        x.color_space().device_rgb();
        x.bits_per_component(8);
        x.decode_parms().predictor(Predictor::PngUp).colors(3).bits_per_component(8).columns(wpx);
        x.s_mask(mask);
        x.finish();
        let mut m = pdf.image_xobject(mask, &img.alpha_zlib);
        m.filter(Filter::FlateDecode);
        m.width(wpx);
        m.height(hpx);
        m.color_space().device_gray();
        m.bits_per_component(8);
        m.decode_parms().predictor(Predictor::PngUp).colors(1).bits_per_component(8).columns(wpx);
        m.finish();
        // The image's physical size is its pixel count over the DPI, which is the placed box
        // (the box was made from this frame); PDF's y axis runs up from the page bottom.
        let iw = img.frame.width_mm() * PT_PER_MM;
        let ih = img.frame.height_mm() * PT_PER_MM;
        let x0 = placed.x_mm * PT_PER_MM;
        let y0 = (layout.length_mm - placed.y_mm - img.frame.height_mm()) * PT_PER_MM;
        content.save_state();
        content.transform([iw as f32, 0.0, 0.0, ih as f32, x0 as f32, y0 as f32]);
        content.x_object(Name(names[i].as_bytes()));
        content.restore_state();
    }
    pdf.stream(content_id, &content.finish());
    pdf.finish()
}
