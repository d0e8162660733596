//! Progress of the long computations, told to an observer the caller chooses: the command
//! line draws a bar on a terminal, a library user may count steps or ignore them. The library
//! never touches the terminal, and observing changes no result: the same work runs, and its
//! results are collected in the same fixed order, whatever the observer.

/// Told when a stage of a long computation begins and each time one of its steps ends.
/// Steps of a parallel stage end on any thread, in any order.
pub trait Progress: Sync {
    /// A stage of `steps` steps begins; `stage` names it for a reader.
    fn begin(&self, stage: &str, steps: u64);
    /// One step of the current stage ended.
    fn step(&self);
}

/// The observer that observes nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct Silent;

impl Progress for Silent {
    fn begin(&self, _stage: &str, _steps: u64) {}
    fn step(&self) {}
}

#[cfg(test)]
pub(crate) mod counting {
    use super::Progress;
    use std::sync::Mutex;

    /// Records every stage begun and counts the steps of each (test support).
    #[derive(Debug, Default)]
    pub struct Counting {
        /// (stage, steps announced, steps ended).
        pub stages: Mutex<Vec<(String, u64, u64)>>,
    }

    impl Progress for Counting {
        fn begin(&self, stage: &str, steps: u64) {
            self.stages
                .lock()
                .unwrap()
                .push((stage.to_string(), steps, 0));
        }
        fn step(&self) {
            if let Some(s) = self.stages.lock().unwrap().last_mut() {
                s.2 += 1;
            }
        }
    }
}
