//! The page checks a few limits before it asks the worker (to answer at the control at once); those copies must
//! say what src/limits.rs says, which the worker checks again.

use salto::limits::{FLIGHT_TIME_RANGE, MAX_BVH_BYTES};

fn page_module(name: &str) -> String {
    std::fs::read_to_string(format!("{}/www/{name}", env!("CARGO_MANIFEST_DIR"))).expect("the page's module")
}

/// The right-hand side of `const NAME = ...;` in a page module.
fn constant<'a>(text: &'a str, name: &str) -> &'a str {
    let start = text.find(&format!("const {name} = ")).unwrap_or_else(|| panic!("{name} is defined")) + name.len() + 9;
    text[start..].split(';').next().unwrap().trim()
}

#[test]
fn the_pages_flight_range_is_the_cores() {
    let text = page_module("takeoff.js");
    let v = constant(&text, "FLIGHT_RANGE");
    let nums: Vec<f64> = v.trim_matches(['[', ']']).split(',').map(|x| x.trim().parse().unwrap()).collect();
    assert_eq!(nums, [FLIGHT_TIME_RANGE.0, FLIGHT_TIME_RANGE.1]);
}

#[test]
fn the_pages_bvh_file_limit_is_the_cores() {
    let text = page_module("capture.js");
    let v = constant(&text, "MAX_FILE_BYTES");
    let product: usize = v.split('*').map(|x| x.trim().parse::<usize>().unwrap()).product();
    assert_eq!(product, MAX_BVH_BYTES);
}
