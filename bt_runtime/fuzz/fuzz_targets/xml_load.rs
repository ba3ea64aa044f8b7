//! Fuzz target: load any text as a BT.CPP XML file; build and tick whatever loads.
#![no_main]

use std::sync::Arc;

use bt_runtime::{Factory, ManualClock};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(xml) = std::str::from_utf8(data) else {
        return;
    };
    let clock = Arc::new(ManualClock::new());
    let mut factory = Factory::new();
    factory.set_clock(clock.clone());
    let project = match factory.load_str(xml, "fuzz.xml") {
        Ok(p) => p,
        Err(e) => {
            let _ = e.to_string();
            return;
        }
    };
    let Ok(mut tree) = factory.create_tree(&project, None) else {
        return;
    };
    let _ = bt_runtime::loggers::tree_xml(&tree, Some(&factory));
    for _ in 0..5 {
        clock.advance_ms(50);
        if tree.tick_once().is_err() {
            break;
        }
    }
    tree.halt();
});
