#[derive(Clone, Copy, Debug, Default, tvdyn::Model)]
#[tvdyn(urdf = "tests/robots/nsk_two_link.urdf")]
struct Arm;

use tvdyn::{Kinematics, Vector};

// A frame named at compile time that is not a link of the URDF: the error names it and the closest link.
const TIP: usize = Arm::frame("vesel");

fn main() {
    let tip = Arm.frame_pose::<TIP>(&Vector::zeros());
    println!("{tip:?}");
}
