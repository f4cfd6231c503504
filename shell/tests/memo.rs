//! The shell's caches for models (`fmi2_shell::memo`): a hit makes
//! nothing, a miss makes once, the LRU keeps its most recent keys.
use fmi2_shell::memo::{cached, cached_lru, cached_ref, Slot};

#[test]
fn a_slot_makes_once_per_key() {
    let mut slot: Slot<u32, f64> = None;
    let mut made = 0;
    let mut get = |slot: &mut Slot<u32, f64>, k: u32| {
        cached(slot, k, || {
            made += 1;
            f64::from(k) * 0.5
        })
    };
    assert_eq!(get(&mut slot, 2), 1.0);
    assert_eq!(get(&mut slot, 2), 1.0);
    assert_eq!(get(&mut slot, 3), 1.5);
    assert_eq!(get(&mut slot, 2), 1.0);
    assert_eq!(made, 3);
    assert_eq!(cached_ref(&mut slot, 2, || unreachable!()), &1.0);
}

#[test]
fn the_lru_keeps_a_cycle_of_its_size() {
    let mut slots: [Slot<u32, u32>; 3] = [None; 3];
    let mut made = Vec::new();
    let mut get = |slots: &mut [Slot<u32, u32>; 3], k: u32| {
        cached_lru(slots, k, || {
            made.push(k);
            k * 10
        })
    };
    // a cycle of three keys: made once each, then always hits
    for _ in 0..4 {
        for k in [1, 2, 3] {
            assert_eq!(get(&mut slots, k), k * 10);
        }
    }
    // a fourth key drops the least recently used (1), keeps 2 and 3
    assert_eq!(get(&mut slots, 4), 40);
    assert_eq!(get(&mut slots, 3), 30);
    assert_eq!(get(&mut slots, 2), 20);
    assert_eq!(get(&mut slots, 1), 10);
    assert_eq!(made, [1, 2, 3, 4, 1]);
}

#[test]
fn a_derived_value_is_made_once_until_emptied_and_a_failure_keeps_none() {
    use fmi2_shell::Derived;
    let mut cache: Derived<Option<u32>> = Derived(None);
    let mut made = 0;
    let mut get = |cache: &mut Derived<Option<u32>>, fail: bool| {
        cache.get_or_try_fill(|| {
            made += 1;
            if fail {
                Err("refused")
            } else {
                Ok(made)
            }
        })
    };
    assert_eq!(get(&mut cache, true), Err("refused"));
    assert_eq!(cache.0, None);
    assert_eq!(get(&mut cache, false), Ok(2));
    assert_eq!(get(&mut cache, true), Ok(2)); // kept: make not called
    cache.0 = None;
    assert_eq!(get(&mut cache, false), Ok(3));
}
