//! The viewer as a browser fetches it: `GET /` and `GET /viewer/...` through reqwest.
//! (The page itself runs in headless Chromium: `scripts/browser.sh`.)

mod common;

use baxter_kinematics::api::ServiceLimits;
use baxter_kinematics::api::ops::OpsConfig;
use baxter_kinematics::viewer;
use common::{assert_problem, spawn_app, spawn_app_ops};

#[tokio::test]
async fn the_page_is_html_with_a_same_origin_policy() {
    let app = spawn_app().await;
    let res = app.client.get(app.url("/")).send().await.unwrap();
    assert_eq!(res.status(), 200);
    let h = res.headers().clone();
    assert_eq!(h["content-type"], "text/html; charset=utf-8");
    assert_eq!(h["cache-control"], "no-cache");
    assert_eq!(h["x-content-type-options"], "nosniff");
    let csp = h["content-security-policy"].to_str().unwrap();
    assert!(csp.starts_with("default-src 'self'") && csp.contains("connect-src 'self'"), "{csp}");
    let body = res.text().await.unwrap();
    assert!(body.starts_with("<!doctype html>"), "{}", &body[..40]);
    assert!(body.contains("src=\"/viewer/viewer.js\""), "the page loads its script");
    assert_eq!(body.as_bytes(), viewer::asset("index.html").unwrap().1, "GET / is the embedded page");
}

#[tokio::test]
async fn every_asset_is_served_with_its_content_type_and_etag() {
    let app = spawn_app().await;
    let mut total = 0;
    for path in viewer::asset_paths() {
        let (ct, bytes) = viewer::asset(path).unwrap();
        let res = app.client.get(app.url(&format!("/viewer/{path}"))).send().await.unwrap();
        assert_eq!(res.status(), 200, "{path}");
        assert_eq!(res.headers()["content-type"], ct, "{path}");
        assert_eq!(res.headers()["etag"], viewer::etag(path).unwrap(), "{path}");
        let body = res.bytes().await.unwrap();
        assert_eq!(&body[..], bytes, "{path}");
        total += body.len();
    }
    for (path, ct) in [
        ("viewer.js", "text/javascript; charset=utf-8"),
        ("three/three.module.min.js", "text/javascript; charset=utf-8"),
        ("viewer.css", "text/css; charset=utf-8"),
        ("robot/robot.glb", "model/gltf-binary"),
        ("robot/robot.json", "application/json"),
        ("three/LICENSE", "text/plain; charset=utf-8"),
    ] {
        assert_eq!(viewer::asset(path).map(|a| a.0), Some(ct), "{path}");
    }
    assert!(total < 8 * 1024 * 1024, "assets {total} bytes, over the 8 MB budget");
}

#[tokio::test]
async fn a_known_etag_gets_304_and_no_body() {
    let app = spawn_app().await;
    let tag = viewer::etag("viewer.js").unwrap();
    let res = app.client.get(app.url("/viewer/viewer.js")).header("if-none-match", tag).send().await.unwrap();
    assert_eq!(res.status(), 304);
    assert_eq!(res.headers()["etag"], tag);
    assert!(res.bytes().await.unwrap().is_empty());
    let res = app
        .client
        .get(app.url("/viewer/viewer.js"))
        .header("if-none-match", "\"stale\"")
        .send()
        .await
        .unwrap();
    assert_eq!(res.status(), 200);
}

#[tokio::test]
async fn an_unknown_asset_is_a_404_problem() {
    let app = spawn_app().await;
    for path in ["/viewer/nope.js", "/viewer/", "/viewer/../Cargo.toml", "/viewer/robot/robot.glb.bak"] {
        let res = app.client.get(app.url(path)).send().await.unwrap();
        assert_eq!(res.headers()["content-type"], "application/problem+json", "{path}");
        let status = res.status().as_u16();
        let body: serde_json::Value = res.json().await.unwrap();
        assert_problem(status, &body, 404, None);
    }
    let res = app.client.post(app.url("/")).body("x").send().await.unwrap();
    assert_eq!(res.status(), 405, "the page is GET only");
}

#[tokio::test]
async fn with_a_token_the_page_loads_but_the_api_still_needs_it() {
    let ops = OpsConfig { auth_token: Some("s3cret".into()), ..Default::default() };
    let app = spawn_app_ops(ServiceLimits::default(), ops).await;
    for path in ["/", "/viewer/viewer.js", "/viewer/robot/robot.glb"] {
        let res = app.client.get(app.url(path)).send().await.unwrap();
        assert_eq!(res.status(), 200, "{path} is public: static files, no data");
    }
    let res = app.client.get(app.url("/robot")).send().await.unwrap();
    assert_eq!(res.status(), 401, "the API is not");
    let res = app.client.get(app.url("/viewer/nope.js")).send().await.unwrap();
    assert_eq!(res.status(), 401, "paths outside the embedded set are not public");
}
