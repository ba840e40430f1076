//! A scatter flown a chunk at a time is the scatter flown at once: the same throws in the same
//! order, the same flights, the same counts and landing spread, whatever the chunk's size.

use boomsim::sim::{Preset, SimConfig, Simulator};
use boomsim::study::batch::{self, Control, Forgiveness, ScatterThrow, fly_scatter_chunks};

use crate::common::design;

#[test]
fn chunks_of_any_size_give_the_whole_scatter() {
    let d = design("classic2d");
    let throw = d.throw.unwrap();
    let boomerang = d.boomerang();
    let sim = Simulator::new(&boomerang, &SimConfig::preset(Preset::Coarse)).unwrap();
    let spec = Forgiveness {
        throws: 37,
        ..Forgiveness::default()
    };
    let whole = batch::fly_scatter(&sim, &throw, &spec, &Control::default()).unwrap();
    assert_eq!(whole.throws.len(), 37);
    for chunk in [1, 5, 36, 37, 4096] {
        let mut seen: Vec<ScatterThrow> = Vec::new();
        let mut firsts = Vec::new();
        let stats = fly_scatter_chunks(
            &sim,
            &throw,
            &spec,
            &Control::default(),
            chunk,
            |first, c| {
                assert!(c.len() <= chunk, "a chunk holds at most {chunk} throws");
                firsts.push(first);
                seen.extend_from_slice(c);
                true
            },
        )
        .unwrap();
        assert_eq!(
            seen, whole.throws,
            "chunk {chunk}: the same throws and flights"
        );
        assert_eq!(
            stats,
            whole.stats(),
            "chunk {chunk}: the same counts and spread"
        );
        let expected: Vec<usize> = (0..37).step_by(chunk).collect();
        assert_eq!(
            firsts, expected,
            "chunk {chunk}: each chunk starts where the last ended"
        );
    }
    let streamed = batch::forgiveness(&sim, &throw, &spec, &Control::default()).unwrap();
    assert_eq!(streamed, whole.stats());
}

#[test]
fn a_sink_that_stops_stops_the_scatter() {
    let d = design("classic2d");
    let boomerang = d.boomerang();
    let sim = Simulator::new(&boomerang, &SimConfig::preset(Preset::Coarse)).unwrap();
    let spec = Forgiveness {
        throws: 50,
        ..Forgiveness::default()
    };
    let mut chunks = 0;
    let r = fly_scatter_chunks(
        &sim,
        &d.throw.unwrap(),
        &spec,
        &Control::default(),
        10,
        |_, _| {
            chunks += 1;
            chunks < 2
        },
    );
    assert!(
        matches!(r, Err(batch::BatchError::Cancelled { .. })),
        "{r:?}"
    );
    assert_eq!(chunks, 2, "no chunk is flown after the sink said stop");
}

#[test]
fn keeping_every_throw_is_refused_beyond_the_memory_bound() {
    let d = design("classic2d");
    let boomerang = d.boomerang();
    let sim = Simulator::new(&boomerang, &SimConfig::preset(Preset::Coarse)).unwrap();
    let spec = Forgiveness {
        throws: batch::MAX_KEPT_THROWS + 1,
        ..Forgiveness::default()
    };
    let r = batch::fly_scatter(&sim, &d.throw.unwrap(), &spec, &Control::default());
    assert!(
        matches!(r, Err(batch::BatchError::TooLarge { .. })),
        "{r:?}"
    );
}
