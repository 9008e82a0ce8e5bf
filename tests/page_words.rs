//! The page puts the core's names into words: each name the core can report needs its words in every language.

use salto::optimize::run::status_name;
use salto::optimize::sqp::Status;

#[test]
fn every_status_the_core_reports_has_words_in_each_language() {
    let text = std::fs::read_to_string(format!("{}/www/i18n.js", env!("CARGO_MANIFEST_DIR"))).unwrap();
    for s in Status::ALL {
        let key = format!("    status_{}: \"", status_name(s));
        assert_eq!(text.matches(&key).count(), 2, "{key} in English and Chinese");
    }
}
