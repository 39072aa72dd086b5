//! Issue 18, validation 2: `deck_end_rotation` at a crawl against the closed form. A force P
//! crossing a simply supported span L turns its end by θ(a) = P a (L − a)(2L − a) / (6 EI L)
//! when it stands at a from that end, greatest at a = L (1 − 1/√3): θ_max = P L² / (9√3 EI).
//! On a chain of two such spans the pier's kink is the two deck ends' rotations added; with
//! one force on the deck at a time it is the same θ_max. Over a continuous pier the track does
//! not kink, so the check leaves that support out. The limits are written from the values the
//! assessment cites (ENV 1991-3 G.3.1.2.3): 6.5e-3 rad at an abutment, 10e-3 rad between decks.

mod common;

use std::path::Path;

use railbridge_assess::bridge::Bridge;
use railbridge_assess::checks::{Check, verdict};
use railbridge_assess::points;
use railbridge_assess::train::Train;

const L: f64 = 20.0;
const EI: f64 = 8.0e9;
const P: f64 = 1.0e5;
const CRAWL: f64 = 3.0;

fn chain(continuous: bool) -> Bridge {
    let text = format!(
        "name = \"chain\"\nspans = [{L}, {L}]\ncontinuous = {continuous}\nE = {EI}\nI = 1.0\n\
         mass = 1.0e4\ndamping = 0.02\ntrack = \"ballasted\"\nline_speed = 160\n\
         element_length = 1.0\n"
    );
    Bridge::from_text(&text, Path::new("chain.toml")).unwrap()
}

#[test]
fn a_crawling_force_turns_the_deck_ends_as_the_closed_form_says() {
    let a = common::assess_at(
        &common::runner(),
        &[chain(false), chain(true)],
        &[Train::moving_force(P)],
        &[CRAWL],
    );
    let theta_max = P * L * L / (9.0 * 3.0_f64.sqrt() * EI);

    // The simply supported chain: every support kinks by θ_max.
    let r = &a[0].trains[0].responses[0];
    assert_eq!(r.support_rotation.len(), 3);
    for (j, &theta) in r.support_rotation.iter().enumerate() {
        eprintln!("support {}: {theta:.6e} against {theta_max:.6e}", j + 1);
        assert!(
            (theta / theta_max - 1.0).abs() < 0.01,
            "support {}: {theta} against {theta_max}",
            j + 1
        );
    }
    let pts = points(&a[0], &a[0].trains[0], Check::DeckEndRotation);
    let v = verdict(&pts, (CRAWL, CRAWL)).unwrap();
    // The abutments (limit 6.5e-3 rad) govern over the pier (10e-3 rad) at equal kinks.
    assert!(v.worst.span == 1 || v.worst.span == 3, "{v:?}");
    assert_eq!(v.worst.limit, 6.5e-3);
    assert!(v.pass);

    // The continuous girder: the pier does not kink, and the check reads the abutments only.
    let r = &a[1].trains[0].responses[0];
    assert!(r.support_rotation[1].abs() < 1e-3 * theta_max, "{r:?}");
    let pts = points(&a[1], &a[1].trains[0], Check::DeckEndRotation);
    assert!(pts.iter().all(|p| p.span != 2), "{pts:?}");
    // Its end rotation is smaller than the simple span's: the far span restrains the pier.
    assert!(r.support_rotation[0] < theta_max);
}
