//! The OpenAPI schemas of the joint inputs: one arm's joint vector in its three forms, both
//! arms' joints, and either.

use super::JointInput;
use crate::model::N_JOINTS;

/// The OpenAPI schema of a joint vector: 7 numbers in the order s0, s1, e0, e1, w0, w1, w2, an
/// object keyed by joint name, short (`"e1"`) or full (`"left_e1"`, matching `arm`), or a ROS
/// JointState.
pub struct JointVectorSchema;

impl utoipa::PartialSchema for JointVectorSchema {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::schema::{ArrayBuilder, ObjectBuilder, OneOfBuilder, Type};
        let number = || ObjectBuilder::new().schema_type(Type::Number);
        let numbers = || ArrayBuilder::new().items(number());
        OneOfBuilder::new()
            .item(
                numbers()
                    .min_items(Some(N_JOINTS))
                    .max_items(Some(N_JOINTS))
                    .description(Some("Seven values in chain order s0, s1, e0, e1, w0, w1, w2")),
            )
            .item(
                ObjectBuilder::new()
                    .schema_type(Type::Object)
                    .additional_properties(Some(number()))
                    .description(Some("Values keyed by short (e1) or full (left_e1) joint name")),
            )
            .item(
                ObjectBuilder::new()
                    .schema_type(Type::Object)
                    .property("name", ArrayBuilder::new().items(ObjectBuilder::new().schema_type(Type::String)))
                    .property("position", numbers())
                    .property("velocity", numbers())
                    .property("effort", numbers())
                    .required("name")
                    .description(Some(
                        "A ROS sensor_msgs/JointState: full names in any order; other joints \
                         (the other arm, head_pan) are ignored",
                    )),
            )
            .description(Some("A joint vector (rad, or deg with angle_unit deg)"))
            .examples([serde_json::json!({"s0": 0.0, "s1": -0.55, "e0": 0.0, "e1": 0.75, "w0": 0.0, "w1": 1.26, "w2": 0.0})])
            .into()
    }
}

impl utoipa::ToSchema for JointVectorSchema {}

/// The OpenAPI schema of both arms' joints (read by [`JointInput::both_positions`]):
/// `{"left", "right"}`, 14 numbers or a JointState naming both arms' joints.
pub struct BothArms;

impl utoipa::PartialSchema for BothArms {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::Ref;
        use utoipa::openapi::schema::{
            AdditionalProperties, ArrayBuilder, ObjectBuilder, OneOfBuilder, Schema, Type,
        };
        let one = || Ref::from_schema_name("JointVectorSchema");
        let joint_state = ObjectBuilder::new()
            .title(Some("BothArmsJointState"))
            .schema_type(Type::Object)
            .property("name", ArrayBuilder::new().items(ObjectBuilder::new().schema_type(Type::String)))
            .property("position", ArrayBuilder::new().items(ObjectBuilder::new().schema_type(Type::Number)))
            .required("name")
            .description(Some(
                "A ROS sensor_msgs/JointState naming both arms' joints (left_s0 …, right_s0 …)",
            ));
        OneOfBuilder::new()
            .item(
                ObjectBuilder::new()
                    .title(Some("BothArmsByArm"))
                    .schema_type(Type::Object)
                    .property("left", one())
                    .property("right", one())
                    .additional_properties(Some(AdditionalProperties::<Schema>::FreeForm(false)))
                    .description(Some("Each arm's joint vector keyed by arm; an omitted arm is at the Baxter SDK's untucked pose where the endpoint says so")),
            )
            .item(
                ArrayBuilder::new()
                    .items(ObjectBuilder::new().schema_type(Type::Number))
                    .min_items(Some(2 * N_JOINTS))
                    .max_items(Some(2 * N_JOINTS))
                    .description(Some("Fourteen values: the left arm's s0…w2, then the right arm's")),
            )
            .item(joint_state)
            .description(Some("Both arms' joints (rad, or deg with angle_unit deg)"))
            .into()
    }
}

impl utoipa::ToSchema for BothArms {
    fn schemas(schemas: &mut Vec<(String, utoipa::openapi::RefOr<utoipa::openapi::schema::Schema>)>) {
        use utoipa::PartialSchema;
        schemas.push(("JointVectorSchema".into(), JointVectorSchema::schema()));
    }
}

/// The OpenAPI schema of the joints of an endpoint that takes `"arm": "both"`: one arm's joint
/// vector, or with `"arm": "both"` both arms' ([`BothArms`]).
pub struct JointsOrBothArms;

impl utoipa::PartialSchema for JointsOrBothArms {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::Ref;
        use utoipa::openapi::schema::AnyOfBuilder;
        AnyOfBuilder::new()
            .item(Ref::from_schema_name("JointVectorSchema"))
            .item(Ref::from_schema_name("BothArms"))
            .description(Some("One arm's joint vector; with \"arm\": \"both\", both arms' joints"))
            .into()
    }
}

impl utoipa::ToSchema for JointsOrBothArms {
    fn schemas(schemas: &mut Vec<(String, utoipa::openapi::RefOr<utoipa::openapi::schema::Schema>)>) {
        use utoipa::PartialSchema;
        schemas.push(("JointVectorSchema".into(), JointVectorSchema::schema()));
        schemas.push(("BothArms".into(), BothArms::schema()));
    }
}

// A request's joint vector is documented as one; fields read otherwise (a per-joint cap, held
// joints) say so with their own `value_type`.
crate::api::wire::options::documented_as!(JointInput => JointVectorSchema);
