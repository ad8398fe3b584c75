//! `drape.html`: one self-contained page that shows a glTF binary (`garment3d.glb`) orbitable in
//! a browser with no network access.
//!
//! The page inlines `assets/viewer.min.js` — three.js with its GLTFLoader and OrbitControls,
//! bundled from the npm registry at build time by `viewer/` (see `assets/README.md`) — and embeds
//! the glb as base64 (RFC 4648 §4, standard alphabet, padded) in a
//! `<script type="application/octet-stream">` element. The script frames the camera on the
//! bounding box of the garment (every mesh but `garment3d.glb`'s body proxy node, which is still
//! shown; the whole model when there is nothing else) so that all eight box corners are in view,
//! lights it (hemisphere light, a key light riding with the camera, a back fill), and sets
//! `window.__unseamReady = true` and `data-state="ready"` on `<body>` once the first frame is
//! drawn; on failure it shows the message, sets `window.__unseamError` and calls `console.error`.
//!
//! Invariants: the output is a pure function of its inputs (byte-identical for the same glb and
//! title); it references no URL — a Content-Security-Policy (`default-src 'none'`, inline script
//! and style, `blob:`/`data:` images and fetches only) makes the browser refuse any load the page
//! would attempt; the title is HTML-escaped; the bundle contains no `</script`, `<script` or
//! `<!--` (checked by `viewer/build.mjs` and by a test here), so inlining it is safe.

/// The bundled viewer: three.js + GLTFLoader + OrbitControls + `viewer/src/main.js`, minified.
const VIEWER_JS: &str = include_str!("../assets/viewer.min.js");

/// Background of the page and the 3D view (`viewer/src/main.js` uses the same colour).
pub const BACKGROUND_RGB: [u8; 3] = [0xdc, 0xdc, 0xdc];

/// Content-Security-Policy of the page: nothing may be loaded from anywhere but the page itself
/// (inline script and style) and the `blob:`/`data:` URLs the loader makes for embedded textures.
const CSP: &str = "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; \
                   img-src blob: data:; connect-src blob: data:";

const STYLE: &str = "html,body{margin:0;height:100%;overflow:hidden;background:#dcdcdc;\
color:#222;font:14px/1.4 system-ui,sans-serif}\
#unseam-view{position:fixed;inset:0}\
#unseam-view canvas{display:block}\
h1{position:fixed;top:0;left:0;margin:0;padding:8px 12px;font-size:16px;font-weight:600;\
pointer-events:none}\
#unseam-status{position:fixed;bottom:0;left:0;padding:6px 12px;pointer-events:none}\
body[data-state=error] #unseam-status{top:40%;bottom:auto;right:0;text-align:center;\
color:#b00020;font-size:18px;font-weight:600;background:#fff}";

/// The page showing `glb` under `title`.
pub fn drape_html(glb: &[u8], title: &str) -> String {
    let title = escape_html(title);
    let data = base64(glb);
    let mut page = String::with_capacity(VIEWER_JS.len() + data.len() + 2048);
    page.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    page.push_str("<meta http-equiv=\"Content-Security-Policy\" content=\"");
    page.push_str(CSP);
    page.push_str(
        "\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n",
    );
    page.push_str("<title>");
    page.push_str(&title);
    page.push_str("</title>\n<style>");
    page.push_str(STYLE);
    page.push_str(
        "</style>\n</head>\n<body data-state=\"loading\">\n<div id=\"unseam-view\"></div>\n",
    );
    page.push_str("<h1>");
    page.push_str(&title);
    page.push_str("</h1>\n<div id=\"unseam-status\" role=\"status\">Loading the model…</div>\n");
    page.push_str("<noscript><p>This page needs JavaScript to show the 3D model.</p></noscript>\n");
    page.push_str("<script id=\"unseam-glb\" type=\"application/octet-stream\">");
    page.push_str(&data);
    page.push_str("</script>\n<script>\n");
    page.push_str(VIEWER_JS);
    page.push_str("</script>\n</body>\n</html>\n");
    page
}

/// `text` with the five HTML-special characters replaced by character references.
fn escape_html(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

/// Base64 of `bytes` (RFC 4648 §4: standard alphabet, `=` padding, no line breaks).
fn base64(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [chunk[0], *chunk.get(1).unwrap_or(&0), *chunk.get(2).unwrap_or(&0)];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(ALPHABET[((n >> (18 - 6 * k)) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// RFC 4648 §4 decoding, strict (for the tests only).
    fn decode(text: &str) -> Vec<u8> {
        let value = |c: u8| -> u32 {
            match c {
                b'A'..=b'Z' => u32::from(c - b'A'),
                b'a'..=b'z' => u32::from(c - b'a') + 26,
                b'0'..=b'9' => u32::from(c - b'0') + 52,
                b'+' => 62,
                b'/' => 63,
                _ => panic!("not a base64 character: {c}"),
            }
        };
        assert_eq!(text.len() % 4, 0, "base64 length must be a multiple of 4");
        let mut out = Vec::new();
        for quad in text.as_bytes().chunks(4) {
            let pad = quad.iter().filter(|&&c| c == b'=').count();
            let n = quad[..4 - pad]
                .iter()
                .enumerate()
                .fold(0u32, |n, (k, &c)| n | value(c) << (18 - 6 * k));
            out.extend_from_slice(&n.to_be_bytes()[1..4 - pad]);
        }
        out
    }

    /// The glb payload of a page.
    fn embedded(page: &str) -> &str {
        let open = "<script id=\"unseam-glb\" type=\"application/octet-stream\">";
        let start = page.find(open).map(|i| i + open.len()).expect("glb element");
        let len = page[start..].find("</script>").expect("glb element closed");
        &page[start..start + len]
    }

    #[test]
    fn base64_matches_rfc4648_vectors() {
        let vectors = [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ];
        for (plain, coded) in vectors {
            assert_eq!(base64(plain.as_bytes()), coded, "base64({plain:?})");
        }
        assert_eq!(base64(&[0xfb, 0xff, 0xbf]), "+/+/");
    }

    #[test]
    fn glb_round_trips_through_the_page() {
        // Every byte value, at every length mod 3.
        for len in [0usize, 1, 2, 3, 255, 256, 257, 1000] {
            let glb: Vec<u8> = (0..len).map(|i| (i * 37 % 256) as u8).collect();
            let page = drape_html(&glb, "t");
            assert_eq!(decode(embedded(&page)), glb, "length {len}");
        }
    }

    #[test]
    fn title_is_escaped() {
        let page = drape_html(b"glTF", "<script>alert('x')</script> & \"q\"");
        let want = "&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; &quot;q&quot;";
        assert!(page.contains(&format!("<title>{want}</title>")));
        assert!(page.contains(&format!("<h1>{want}</h1>")));
        assert!(!page.contains("<script>alert"));
        // Only the two script elements of the page itself.
        assert_eq!(page.matches("<script").count(), 2);
        assert_eq!(page.matches("</script>").count(), 2);
    }

    #[test]
    fn bundle_is_safe_to_inline() {
        let lower = VIEWER_JS.to_ascii_lowercase();
        for bad in ["</script", "<script", "<!--"] {
            assert!(!lower.contains(bad), "viewer.min.js contains {bad}");
        }
        assert!(VIEWER_JS.starts_with("/*!"), "licence header kept");
        assert!(VIEWER_JS.contains("The MIT License") && VIEWER_JS.contains("three.js authors"));
        // One background colour: the page's CSS, the 3D scene's (minified to decimal) and the
        // constant the browser test compares screenshots with.
        let [r, g, b] = BACKGROUND_RGB;
        assert!(STYLE.contains(&format!("background:#{r:02x}{g:02x}{b:02x}")));
        let rgb = (u32::from(r) << 16) | (u32::from(g) << 8) | u32::from(b);
        assert!(VIEWER_JS.contains(&rgb.to_string()), "scene background {rgb:#08x}");
        // The camera is framed on the garment, leaving out garment3d.glb's body proxy node.
        assert!(VIEWER_JS.contains(&format!("\"{}\"", crate::glb::BODY_NODE)));
    }

    #[test]
    fn page_loads_nothing_from_the_network() {
        let page = drape_html(b"glTF-model", "shirt");
        // The only URL in the page is the XHTML namespace three.js passes to createElementNS (a
        // name, never fetched). (The loader's URL-resolving regexes spell `https?:\/\/`, which
        // is not a URL.)
        let allowed = "http://www.w3.org/1999/xhtml";
        let mut urls = 0;
        for (i, _) in page.match_indices("://") {
            let scheme = page[..i].rfind(|c: char| !c.is_ascii_alphanumeric()).map_or(0, |j| j + 1);
            let url = &page[scheme..page.len().min(i + 60)];
            assert!(url.starts_with(allowed), "page contains a URL: {url}");
            urls += 1;
        }
        assert!(urls <= 1, "the namespace constant appears {urls} times");
        for attr in [" src=", " href=", "@import", "url("] {
            assert!(!page.contains(attr), "page references a resource with {attr}");
        }
        assert!(page.contains(&format!("content=\"{CSP}\"")));
        assert!(CSP.starts_with("default-src 'none'"));
    }

    #[test]
    fn page_is_deterministic_and_complete() {
        let glb = b"glTF\x02\x00\x00\x00";
        let a = drape_html(glb, "tshirt");
        assert_eq!(a, drape_html(glb, "tshirt"));
        assert!(a.contains(VIEWER_JS));
        assert!(a.contains("__unseamReady"));
        assert!(a.contains("id=\"unseam-status\""));
        assert!(a.starts_with("<!DOCTYPE html>") && a.ends_with("</html>\n"));
    }
}
