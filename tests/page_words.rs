//! The page names what the core names: each status the core can report needs its words in every language, and
//! the models a link may name are the core's.

use salto::api::MODEL_NAMES;
use salto::optimize::run::status_name;
use salto::optimize::sqp::Status;

fn page_module(name: &str) -> String {
    std::fs::read_to_string(format!("{}/www/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

#[test]
fn every_status_the_core_reports_has_words_in_each_language() {
    let text = page_module("i18n.js");
    for s in Status::ALL {
        let key = format!("    status_{}: \"", status_name(s));
        assert_eq!(text.matches(&key).count(), 2, "{key} in English and Chinese");
    }
}

#[test]
fn the_models_a_link_may_name_are_the_cores_and_each_has_words() {
    let share = page_module("share.js");
    let start = share.find("export const MODELS = [").expect("share.js defines MODELS") + 23;
    let list = &share[start..start + share[start..].find(']').unwrap()];
    let models: Vec<&str> = list.split(',').map(|m| m.trim().trim_matches('"')).collect();
    assert_eq!(models, MODEL_NAMES);
    let words = page_module("i18n.js");
    let page = std::fs::read_to_string(format!("{}/index.html", env!("CARGO_MANIFEST_DIR"))).unwrap();
    for m in MODEL_NAMES {
        assert_eq!(words.matches(&format!("    model_{m}: \"")).count(), 2, "model_{m} in English and Chinese");
        assert!(page.contains(&format!("<option value=\"{m}\" data-i18n=\"model_{m}\">")), "{m} in the picker");
    }
}
