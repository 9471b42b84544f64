//! A bare-metal image for `thumbv7em-none-eabihf` whose sections measure what the NSK model and a control
//! step cost in flash (README, "Other scalars", **Without std.**): `_start` runs one f32 step of the generated model and of
//! PD, computed torque and the adaptive robust controller on inputs the optimiser cannot see through, and
//! spins. Built only with `--features firmware` for the embedded target (it has no `main` and its own panic
//! handler).

#![no_std]
#![no_main]
// `#[no_mangle]` on the entry point is what the lint counts as unsafe: the symbol name is the contract.
#![allow(unsafe_code)]

use core::hint::black_box;
use tvdyn::Vector;

#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    loop {}
}

/// The reset entry point.
#[no_mangle]
pub extern "C" fn _start() -> ! {
    let q = black_box(Vector::<2, f32>::new(0.1, 0.2));
    let step = tvdyn_embedded::model_step_f32(&q, &q, &q);
    black_box(step);
    black_box(tvdyn_embedded::step_once(black_box(0.01f32)).ok());
    loop {}
}
