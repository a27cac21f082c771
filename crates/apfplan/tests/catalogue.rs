//! The catalogues and the configuration's one source of truth.

use apfplan::catalogue::catalogue;
use apfplan::planner::{EscapeKind, Preset, Status};
use apfplan::scenario::PlannerSpec;

#[test]
fn every_preset_resolves_back_from_its_own_section() {
    for diagonal in [1.0, 576.2, 1e5] {
        for preset in Preset::ALL {
            let p = preset.params(diagonal);
            let spec = PlannerSpec::of(&p);
            assert_eq!(spec.resolve(diagonal).unwrap(), p, "{preset:?} at {diagonal}");
            // Through the serialisation the bindings pass.
            let text = serde_json::to_string(&spec).unwrap();
            let back: PlannerSpec = serde_json::from_str(&text).unwrap();
            assert_eq!(back.resolve(diagonal).unwrap(), p, "{preset:?} via {text}");
        }
    }
}

#[test]
fn names_round_trip_through_serde_and_the_catalogue() {
    let c = catalogue();
    assert_eq!(c.presets.len(), Preset::ALL.len());
    for (entry, preset) in c.presets.iter().zip(Preset::ALL) {
        assert_eq!(entry.name, preset.name());
        assert_eq!(Preset::from_name(entry.name), Some(preset));
        assert_eq!(serde_json::to_value(preset).unwrap(), serde_json::json!(entry.name));
        assert_eq!(entry.pure_apf, preset != Preset::Guided);
    }
    assert_eq!(c.default_preset, "paper");
    for (entry, status) in c.statuses.iter().zip(Status::ALL) {
        assert_eq!(serde_json::to_value(status).unwrap(), serde_json::json!(entry.name));
        assert_eq!(Status::from_name(entry.name), Some(status));
    }
    for (entry, kind) in c.escape_kinds.iter().zip(EscapeKind::ALL) {
        assert_eq!(serde_json::to_value(kind).unwrap(), serde_json::json!(entry.name));
    }
    assert_eq!(c.families.iter().map(|f| f.name).collect::<Vec<_>>(), ["random", "gnron", "u-trap", "narrow-gap", "lattice", "cylinders", "clutter"]);
}

#[test]
fn a_huge_gain_is_refused_with_its_range() {
    let text = "version: 1\nrobot: {start: [1, 1], goal: [9, 9]}\nworkspace: {bounds: [[0, 0], [10, 10]]}\nplanner: {attractive: {gain: 1e308}}\n";
    let e = apfplan::Scenario::from_text(text).and_then(|s| s.problem(None, None)).unwrap_err().to_string();
    assert!(e.contains("planner.attractive.gain") && e.contains("must be at most"), "{e}");
}
