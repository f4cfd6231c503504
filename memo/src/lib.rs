//! Caches of what a model derives from its FMU state (an evaluation, a
//! period average, a transition matrix), keyed by the arguments they were
//! made from: held in a model as `fmi2_shell::Derived` fields, so they never
//! make two FMU states differ, and rebuilt bit for bit on a miss. A crate of
//! its own without FMI (re-exported as `fmi2_shell::memo`), so that a physics
//! crate can cache what it derives too (the stator's transition matrices).
#![forbid(unsafe_code)]

/// One cached value and the key it was made for.
pub type Slot<K, T> = Option<(K, T)>;

/// The value of `slot` if it was made for `key`, else `make()`, stored there.
pub fn cached_ref<K: PartialEq, T>(slot: &mut Slot<K, T>, key: K, make: impl FnOnce() -> T) -> &T {
    if !matches!(slot, Some((k, _)) if *k == key) {
        *slot = None;
    }
    &slot.get_or_insert_with(|| (key, make())).1
}

/// [`cached_ref`], copied out.
pub fn cached<K: PartialEq, T: Copy>(slot: &mut Slot<K, T>, key: K, make: impl FnOnce() -> T) -> T {
    *cached_ref(slot, key, make)
}

/// [`cached`] over `N` slots, the most recently used first: a hit moves to
/// the front, a miss replaces the least recently used. For keys that cycle
/// through a few values (a coupled steady state settling into a cycle in its
/// last bits), where one slot would miss every time.
pub fn cached_lru<K: PartialEq, T: Copy, const N: usize>(
    slots: &mut [Slot<K, T>; N],
    key: K,
    make: impl FnOnce() -> T,
) -> T {
    let hit = slots
        .iter()
        .position(|s| matches!(s, Some((k, _)) if *k == key));
    // The hit (or the least recently used, to be replaced) moves to the front.
    slots[..=hit.unwrap_or(N - 1)].rotate_right(1);
    cached(&mut slots[0], key, make)
}
