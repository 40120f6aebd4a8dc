//! The browser viewer: one page and its assets, embedded in the binary.
//!
//! `GET /` serves the page; `GET /viewer/<path>` serves its assets: the page's script and style,
//! three.js (npm `three`, MIT; version and integrity in `assets/three/VERSION`) with the add-ons
//! the page uses, and the robot's meshes (decimated from the Baxter description's COLLADA files,
//! BSD, by `scripts/viewer_assets.py`). Nothing is fetched from another host: the page is a client
//! of this service's API like any other.
//!
//! Every asset answers with a strong `ETag` (a hash of its bytes) and `Cache-Control: no-cache`,
//! so a browser revalidates and gets `304 Not Modified` when the binary has not changed. An
//! unknown asset path has no route and falls through to the application's 404 problem+json.

use crate::math::hash::fnv1a64;
use std::sync::LazyLock;

use axum::Router;
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;

/// One embedded file.
struct Asset {
    /// Path under `/viewer/` (the page itself is `index.html`).
    path: &'static str,
    /// The `Content-Type` it is served with.
    content_type: &'static str,
    /// Its bytes.
    bytes: &'static [u8],
}

const JS: &str = "text/javascript; charset=utf-8";
const TEXT: &str = "text/plain; charset=utf-8";

macro_rules! asset {
    ($path:literal, $ct:expr) => {
        Asset { path: $path, content_type: $ct, bytes: include_bytes!(concat!("assets/", $path)) }
    };
}

/// Every file the viewer serves.
static ASSETS: &[Asset] = &[
    asset!("index.html", "text/html; charset=utf-8"),
    asset!("boot.js", JS),
    asset!("viewer.js", JS),
    asset!("viewer.css", "text/css; charset=utf-8"),
    asset!("three/three.module.min.js", JS),
    asset!("three/three.core.min.js", JS),
    asset!("three/addons/controls/OrbitControls.js", JS),
    asset!("three/addons/controls/TransformControls.js", JS),
    asset!("three/addons/loaders/GLTFLoader.js", JS),
    asset!("three/addons/utils/BufferGeometryUtils.js", JS),
    asset!("three/LICENSE", TEXT),
    asset!("three/VERSION", TEXT),
    asset!("robot/robot.glb", "model/gltf-binary"),
    asset!("robot/robot.json", "application/json"),
    asset!("robot/LICENSE", TEXT),
];

/// The page's Content-Security-Policy: everything from this origin only. The one inline script
/// (the import map) is allowed by its hash; the browser test fails if the hash is stale.
pub const CONTENT_SECURITY_POLICY: &str = "default-src 'self'; \
     script-src 'self' 'sha256-qtzNuGoivLFWtkeEdKo/7TZL31mzVdArMN5B9T/gzS4='; \
     style-src 'self'; img-src 'self' data: blob:; connect-src 'self'; \
     object-src 'none'; base-uri 'none'; frame-ancestors 'self'";

/// The embedded file at `path` (relative to `/viewer/`; the page is `index.html`): its content
/// type and bytes, or `None` for a path the viewer does not have.
pub fn asset(path: &str) -> Option<(&'static str, &'static [u8])> {
    ASSETS.iter().find(|a| a.path == path).map(|a| (a.content_type, a.bytes))
}

/// Paths of every embedded file, relative to `/viewer/`.
pub fn asset_paths() -> impl Iterator<Item = &'static str> {
    ASSETS.iter().map(|a| a.path)
}

/// Whether `path` is the page (`/`) or one of its embedded assets (`/viewer/<path>`): static
/// files holding no data, served without the bearer token so that a browser can load the page
/// (which then sends the token on every API call). Any other `/viewer/...` path is not public.
pub fn is_public(path: &str) -> bool {
    path == "/" || path.strip_prefix("/viewer/").is_some_and(|p| asset(p).is_some())
}

/// Strong ETags of every asset, in `ASSETS` order, computed once.
static ETAGS: LazyLock<Vec<String>> = LazyLock::new(|| {
    ASSETS.iter().map(|a| format!("\"{:016x}-{:x}\"", fnv1a64(a.bytes), a.bytes.len())).collect()
});

/// The strong ETag of the asset at `path` (quoted, as sent in the header).
pub fn etag(path: &str) -> Option<&'static str> {
    ASSETS.iter().position(|a| a.path == path).map(|i| ETAGS[i].as_str())
}

/// The answer for one asset, or 304 when `If-None-Match` names its current ETag.
fn respond(index: usize, headers: &HeaderMap) -> Response {
    let a = &ASSETS[index];
    let tag = ETAGS[index].as_str();
    let fresh = headers
        .get_all(header::IF_NONE_MATCH)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(','))
        .any(|t| t.trim() == tag || t.trim() == "*");
    let mut res = if fresh {
        StatusCode::NOT_MODIFIED.into_response()
    } else {
        ([(header::CONTENT_TYPE, HeaderValue::from_static(a.content_type))], a.bytes).into_response()
    };
    let h = res.headers_mut();
    h.insert(header::ETAG, HeaderValue::from_str(tag).expect("an ETag is ASCII"));
    h.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-cache"));
    h.insert(header::X_CONTENT_TYPE_OPTIONS, HeaderValue::from_static("nosniff"));
    if a.path == "index.html" {
        h.insert(header::CONTENT_SECURITY_POLICY, HeaderValue::from_static(CONTENT_SECURITY_POLICY));
    }
    res
}

/// `GET /` (the page) and `GET /viewer/<path>` for every embedded file. Paths it does not have
/// get no route, so the application's fallback answers them (404 problem+json).
pub fn router<S>() -> Router<S>
where
    S: Clone + Send + Sync + 'static,
{
    let mut router = Router::new();
    for (i, a) in ASSETS.iter().enumerate() {
        let handler = get(move |headers: HeaderMap| async move { respond(i, &headers) });
        if a.path == "index.html" {
            router = router.route("/", handler.clone());
        }
        router = router.route(&format!("/viewer/{}", a.path), handler);
    }
    router
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_asset_has_a_content_type_by_its_extension() {
        for a in ASSETS {
            let want = match a.path.rsplit_once('.').map(|(_, e)| e) {
                Some("html") => "text/html; charset=utf-8",
                Some("js") => JS,
                Some("css") => "text/css; charset=utf-8",
                Some("json") => "application/json",
                Some("glb") => "model/gltf-binary",
                _ => TEXT,
            };
            assert_eq!(asset(a.path).map(|(ct, _)| ct), Some(want), "{}", a.path);
        }
        assert_eq!(asset("nope.js"), None);
        assert_eq!(asset("../Cargo.toml"), None);
    }

    #[test]
    fn the_page_names_only_embedded_assets() {
        let (_, page) = asset("index.html").unwrap();
        let page = std::str::from_utf8(page).unwrap();
        let mut named = 0;
        for part in page.split("/viewer/").skip(1) {
            let path: String = part.chars().take_while(|c| !matches!(c, '"' | '\'' | ')' | ' ')).collect();
            if path.ends_with('/') {
                assert!(asset_paths().any(|p| p.starts_with(&path)), "{path}");
            } else {
                assert!(asset(&path).is_some(), "the page names /viewer/{path}, which is not embedded");
            }
            named += 1;
        }
        assert!(named >= 4, "the page names its script, style and the import map's entries");
        assert!(!page.contains("http://") && !page.contains("https://"), "no other host");
    }

    /// SHA-256 (FIPS 180-4), for the CSP hash check only.
    fn sha256(msg: &[u8]) -> [u8; 32] {
        const K: [u32; 64] = [
            0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
            0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
            0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
            0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
            0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
            0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
            0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
            0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2,
        ];
        let mut h: [u32; 8] =
            [0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19];
        let mut data = msg.to_vec();
        data.push(0x80);
        while data.len() % 64 != 56 {
            data.push(0);
        }
        data.extend_from_slice(&((msg.len() as u64) * 8).to_be_bytes());
        for block in data.chunks(64) {
            let mut w = [0u32; 64];
            for i in 0..16 {
                w[i] = u32::from_be_bytes(block[4 * i..4 * i + 4].try_into().unwrap());
            }
            for i in 16..64 {
                let s0 = w[i - 15].rotate_right(7) ^ w[i - 15].rotate_right(18) ^ (w[i - 15] >> 3);
                let s1 = w[i - 2].rotate_right(17) ^ w[i - 2].rotate_right(19) ^ (w[i - 2] >> 10);
                w[i] = w[i - 16].wrapping_add(s0).wrapping_add(w[i - 7]).wrapping_add(s1);
            }
            let [mut a, mut b, mut c, mut d, mut e, mut f, mut g, mut hh] = h;
            for i in 0..64 {
                let s1 = e.rotate_right(6) ^ e.rotate_right(11) ^ e.rotate_right(25);
                let ch = (e & f) ^ (!e & g);
                let t1 = hh.wrapping_add(s1).wrapping_add(ch).wrapping_add(K[i]).wrapping_add(w[i]);
                let s0 = a.rotate_right(2) ^ a.rotate_right(13) ^ a.rotate_right(22);
                let maj = (a & b) ^ (a & c) ^ (b & c);
                let t2 = s0.wrapping_add(maj);
                (hh, g, f, e, d, c, b, a) = (g, f, e, d.wrapping_add(t1), c, b, a, t1.wrapping_add(t2));
            }
            for (x, y) in h.iter_mut().zip([a, b, c, d, e, f, g, hh]) {
                *x = x.wrapping_add(y);
            }
        }
        let mut out = [0u8; 32];
        for (i, v) in h.iter().enumerate() {
            out[4 * i..4 * i + 4].copy_from_slice(&v.to_be_bytes());
        }
        out
    }

    fn base64(bytes: &[u8]) -> String {
        const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        let mut s = String::new();
        for c in bytes.chunks(3) {
            let n = (u32::from(c[0]) << 16)
                | (u32::from(*c.get(1).unwrap_or(&0)) << 8)
                | u32::from(*c.get(2).unwrap_or(&0));
            for k in 0..4 {
                if k <= c.len() {
                    s.push(A[(n >> (18 - 6 * k) & 63) as usize] as char);
                } else {
                    s.push('=');
                }
            }
        }
        s
    }

    #[test]
    fn the_csp_allows_exactly_the_pages_inline_import_map() {
        assert_eq!(base64(&sha256(b"abc")), "ungWv48Bz+pBQUDeXa4iI7ADYaOWF3qctBD/YfIAFa0=");
        let (_, page) = asset("index.html").unwrap();
        let page = std::str::from_utf8(page).unwrap();
        let open = "<script type=\"importmap\">";
        let start = page.find(open).expect("an import map") + open.len();
        let end = start + page[start..].find("</script>").unwrap();
        let want = format!("'sha256-{}'", base64(&sha256(&page.as_bytes()[start..end])));
        assert!(CONTENT_SECURITY_POLICY.contains(&want), "the CSP should name {want}");
        // The import map, the classic boot script and the module: the map is the only inline one.
        assert_eq!(page.matches("<script").count(), 3, "the import map, boot.js and viewer.js");
        assert_eq!(
            page.matches("<script src=\"/viewer/").count()
                + page.matches("<script type=\"module\" src=\"/viewer/").count(),
            2
        );
    }

    #[test]
    fn etags_follow_the_bytes() {
        assert_ne!(etag("viewer.js"), etag("viewer.css"));
        assert_eq!(etag("viewer.js"), etag("viewer.js"));
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(etag("missing"), None);
    }

    #[test]
    fn the_robot_manifest_names_meshes_that_the_glb_holds() {
        let (_, json) = asset("robot/robot.json").unwrap();
        let json = std::str::from_utf8(json).unwrap();
        let (_, glb) = asset("robot/robot.glb").unwrap();
        assert_eq!(&glb[0..4], b"glTF");
        let len = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
        let gltf = std::str::from_utf8(&glb[20..20 + len]).unwrap();
        let mut meshes = 0;
        for part in json.split("\"mesh\": \"").skip(1) {
            let key = &part[..part.find('"').unwrap()];
            assert!(gltf.contains(&format!("\"name\":\"{key}\"")), "{key} is not in robot.glb");
            meshes += 1;
        }
        assert!(meshes >= 20, "{meshes} mesh visuals");
    }
}
