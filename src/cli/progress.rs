//! Progress bars on standard error (indicatif) while a long command runs, only when standard
//! error is a terminal and `--quiet` is not given; otherwise nothing is drawn.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use intact::progress::{Progress, Silent};
use std::io::IsTerminal;
use std::sync::Mutex;

/// The observer of a command: bars on a terminal, else nothing.
pub fn observer(quiet: bool) -> Box<dyn Progress> {
    if quiet || !std::io::stderr().is_terminal() {
        Box::new(Silent)
    } else {
        Box::new(Bars::default())
    }
}

/// One bar per stage; the previous stage's bar is cleared when the next begins, the last
/// one when the command ends.
#[derive(Debug, Default)]
pub struct Bars {
    current: Mutex<Option<ProgressBar>>,
}

impl Progress for Bars {
    fn begin(&self, stage: &str, steps: u64) {
        let bar = ProgressBar::with_draw_target(Some(steps), ProgressDrawTarget::stderr());
        if let Ok(style) = ProgressStyle::with_template(
            "{msg} [{bar:30}] {pos}/{len} ({elapsed}, about {eta} left)",
        ) {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_message(stage.to_string());
        bar.tick();
        if let Ok(mut c) = self.current.lock() {
            if let Some(old) = c.replace(bar) {
                old.finish_and_clear();
            }
        }
    }

    fn step(&self) {
        if let Ok(c) = self.current.lock() {
            if let Some(bar) = c.as_ref() {
                bar.inc(1);
            }
        }
    }
}

impl Drop for Bars {
    fn drop(&mut self) {
        if let Ok(mut c) = self.current.lock() {
            if let Some(bar) = c.take() {
                bar.finish_and_clear();
            }
        }
    }
}
