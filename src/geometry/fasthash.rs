//! Hash maps keyed by integers (vertex bit patterns, edge index pairs), with `rustc-hash`'s
//! Fx hasher: deterministic (no random seed, so reruns are bit-identical) and much faster
//! than SipHash when reading and checking 10⁵-triangle meshes, which are not adversarial here.

/// A hash map with the Fx hasher.
pub type FastMap<K, V> = rustc_hash::FxHashMap<K, V>;

/// An empty map with room for `n` entries.
pub fn fast_map<K, V>(n: usize) -> FastMap<K, V> {
    FastMap::with_capacity_and_hasher(n, Default::default())
}
