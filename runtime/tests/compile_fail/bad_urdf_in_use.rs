#[derive(Clone, Copy, Debug, Default, tvdyn::Model)]
#[tvdyn(urdf = "tests/bad_urdf/negative_mass.urdf")]
struct Arm;

// Code that uses the model in every way still type-checks against the stand-in the derive emits with its
// error: the URDF's error is the only one.
use tvdyn::control::{ComputedTorque, Controller, Gains, InnerLaw, NominalModel};
use tvdyn::sim::{Constant, Plant, Simulator};
use tvdyn::{BaseParameters, Kinematics, Model, Vector};

fn main() {
    let arm = Arm;
    let (q, qd) = (Vector::<2>::new(0.3, 1.1), Vector::<2>::new(0.5, -0.7));
    let phi1 = arm.phi1_nominal();
    let m = arm.mass_matrix(&q, &phi1);
    let c = arm.coriolis(&q, &qd, &phi1);
    let y = arm.regressor(&q, &qd, &qd, &qd);
    let yb = arm.base_regressor(&q, &qd, &qd, &qd);
    let t = arm.kinetic_energy(&q, &qd, &phi1);
    println!("{m} {c} {} {yb} {t}", y.y0);
    let law = InnerLaw::new(NominalModel::from_model(arm), Gains::diagonal([1.0, 1.0], [1.0, 1.0]));
    let mut ct = ComputedTorque::new(law.unwrap());
    let plant = Plant::new(arm, Constant(arm.phi1_nominal()));
    let sim = Simulator::new(plant, 0.001, 1, q);
    ct.reset();
    let x: Vector<{ Arm::P1 }> = Vector::zeros();
    println!("{x} {} {:?}", sim.time(), Arm::JOINT_NAMES);
    // The kinematics too: the frames' constants, a frame by name as a constant index, and every method.
    let tool = arm.frame_pose::<{ Arm::frame("fore") }>(&q);
    let j = arm.frame_jacobian_at(&q, Arm::NF - 1);
    let com = arm.center_of_mass(&q, &phi1);
    let v = arm.potential_energy(&q, &phi1);
    println!("{tool:?} {j:?} {:?} {v} {:?}", com.position, Arm::FRAME_NAMES);
}
