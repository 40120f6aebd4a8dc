//! The committed OpenAPI document is the one the code generates, and the server serves it.
//!
//! Regenerate it with `cargo run -- openapi > openapi/openapi.json`.

mod common;

#[test]
fn committed_openapi_document_is_up_to_date() {
    let committed = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/openapi/openapi.json"))
        .expect("openapi/openapi.json exists");
    let generated = baxter_kinematics::api::openapi_json();
    assert!(
        committed == generated,
        "openapi/openapi.json is stale: run `cargo run -- openapi > openapi/openapi.json` and commit it"
    );
    let doc: serde_json::Value = serde_json::from_str(&generated).unwrap();
    assert!(doc["openapi"].as_str().unwrap().starts_with("3.1"));
    assert!(doc["paths"]["/fk"]["post"].is_object());
}

#[tokio::test]
async fn served_document_equals_the_committed_one_and_docs_page_is_offline() {
    let app = common::spawn_app().await;
    let served = app.client.get(app.url("/openapi.json")).send().await.unwrap();
    assert_eq!(served.headers()["content-type"], "application/json");
    let served = served.text().await.unwrap();
    assert_eq!(served, baxter_kinematics::api::openapi_json());
    let page = app.client.get(app.url("/docs/")).send().await.unwrap();
    assert_eq!(page.status().as_u16(), 200);
    let html = page.text().await.unwrap();
    assert!(html.contains("swagger-ui"), "the docs page is Swagger UI");
    assert!(!html.contains("https://"), "the docs page loads nothing from the internet");
    let init = app.client.get(app.url("/docs/swagger-initializer.js")).send().await.unwrap();
    assert_eq!(init.status().as_u16(), 200);
    assert!(init.text().await.unwrap().contains("/docs/openapi.json"));
}
