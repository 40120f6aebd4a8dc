use super::*;
use serde_json::json;

fn parse(s: &str) -> Result<JointInput, serde_json::Error> {
    serde_json::from_str(s)
}

fn arms(left: Option<[f64; N_JOINTS]>, right: Option<[f64; N_JOINTS]>) -> JointInput {
    JointInput::Arms(Box::new(ArmArrays { left, right }))
}

fn positions(v: Value) -> Result<JointVector, Vec<FieldError>> {
    let robot = Robot::embedded();
    JointInput::Json(v).positions(|| "/joints".into(), &robot.left, AngleUnit::Rad, true)
}

#[test]
fn plain_arrays_stay_unboxed_and_the_rest_is_json() {
    assert_eq!(
        parse("[0, 1, 2, 3, 4, 5, 6.5]").unwrap(),
        JointInput::Array([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.5])
    );
    assert_eq!(parse("[0, 1]").unwrap(), JointInput::Json(json!([0.0, 1.0])));
    assert_eq!(
        parse("[0, 1, 2, 3, 4, 5, 6, 7]").unwrap(),
        JointInput::Json(json!([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]))
    );
    assert_eq!(parse("[0, \"x\"]").unwrap(), JointInput::Json(json!([0.0, "x"])));
    assert_eq!(parse("null").unwrap(), JointInput::Json(Value::Null));
    assert_eq!(parse("{\"s0\": 1}").unwrap(), JointInput::Json(json!({"s0": 1})));
}

#[test]
fn both_arms_plain_arrays_stay_unboxed_and_read_as_their_json() {
    let q = [0.0, -0.5, 0.0, 1.0, 0.0, 0.5, 0.0];
    let r = [0.1, -0.4, 0.0, 1.2, 0.0, 0.6, 0.0];
    let both = parse(&format!("{{\"left\": {q:?}, \"right\": {r:?}}}")).unwrap();
    assert_eq!(both, arms(Some(q), Some(r)));
    assert_eq!(*both.to_value(), json!({"left": q, "right": r}));
    assert_eq!(parse(&format!("{{\"right\": {r:?}}}")).unwrap(), arms(None, Some(r)));
    // `{}` stays an empty object (both arms untucked where the endpoint says so).
    assert_eq!(parse("{}").unwrap(), JointInput::Json(json!({})));
    // Any other form stays JSON, every entry as given and in order.
    let forms = [
        format!("{{\"right\": {r:?}, \"left\": {q:?}}}"),
        format!("{{\"left\": {q:?}, \"s0\": 1}}"),
        format!("{{\"s0\": 1, \"left\": {q:?}}}"),
        format!("{{\"left\": {q:?}, \"right\": {{\"s0\": 1}}}}"),
        format!("{{\"left\": [0, 1], \"right\": {r:?}}}"),
        format!("{{\"left\": {{\"left\": {q:?}}}}}"),
        "{\"left\": null}".to_string(),
    ];
    for form in forms {
        let got = parse(&form).unwrap();
        assert!(matches!(got, JointInput::Json(_)), "{form}: {got:?}");
        let v: Value = serde_json::from_str(&form).unwrap();
        let text = |v: &Value| serde_json::to_string(v).unwrap();
        assert_eq!(text(&got.to_value()), text(&parse_value(&v)), "{form}");
    }
    for twice in [
        format!("{{\"left\": {q:?}, \"left\": {q:?}}}"),
        format!("{{\"left\": {q:?}, \"right\": {r:?}, \"right\": {r:?}}}"),
        format!("{{\"right\": {r:?}, \"left\": {q:?}, \"right\": {r:?}}}"),
        format!("{{\"left\": {q:?}, \"s0\": 1, \"left\": {q:?}}}"),
    ] {
        let e = parse(&twice).unwrap_err();
        assert!(e.to_string().contains("given twice"), "{twice}: {e}");
    }
}

/// A joint input's JSON as the general path reads it: floats for the numbers of arrays.
fn parse_value(v: &Value) -> Value {
    match v {
        Value::Object(m) => Value::Object(m.iter().map(|(k, v)| (k.clone(), parse_value(v))).collect()),
        Value::Array(a) if a.iter().all(Value::is_number) => {
            Value::Array(a.iter().map(|x| number(x.as_f64().unwrap())).collect())
        }
        other => other.clone(),
    }
}

#[test]
fn both_arms_fast_and_general_paths_agree() {
    let robot = Robot::embedded();
    let read = |v: &JointInput, check| v.both_positions(|| "/joints".into(), &robot, AngleUnit::Rad, check);
    let inside = [0.0, -0.5, 0.0, 1.0, 0.0, 0.5, 0.0];
    let mut outside = inside;
    outside[3] = 9.0;
    let mut infinite = inside;
    infinite[1] = f64::INFINITY;
    for (left, right) in [
        (Some(inside), Some(inside)),
        (None, Some(inside)),
        (Some(outside), Some(inside)),
        (Some(inside), Some(outside)),
        (Some(outside), None),
        (Some(infinite), Some(outside)),
    ] {
        let fast = arms(left, right);
        let general = JointInput::Json(fast.to_value().into_owned());
        for check in [true, false] {
            assert_eq!(read(&fast, check), read(&general, check), "{left:?} {right:?} {check}");
        }
    }
    let e = read(&arms(Some(inside), Some(outside)), true).unwrap_err();
    assert_eq!(e[0].pointer, "/joints/right/3");
    // One arm's reader refuses the both-arm form with its words.
    let e = arms(Some(inside), None)
        .positions(|| "/joints".into(), &robot.left, AngleUnit::Rad, true)
        .unwrap_err();
    assert!(e[0].detail.contains("only taken with \"arm\": \"both\""), "{e:?}");
}

#[test]
fn numbers_in_messages_are_short() {
    assert_eq!(fmt_num(2.5), "2.5");
    assert_eq!(fmt_num(-0.05), "-0.05");
    assert_eq!(fmt_num(3.0), "3");
    assert_eq!(fmt_num(0.0), "0");
    assert_eq!(fmt_num(1e300), "1e300");
    assert_eq!(fmt_num(-2.5e-9), "-2.5e-9");
    assert_eq!(fmt_num(123456.0), "123456");
}

#[test]
fn a_repeated_key_is_an_error() {
    let e = parse("{\"s0\": 1, \"s0\": 2}").unwrap_err();
    assert!(e.to_string().contains("given twice"), "{e}");
    assert!(parse("[{\"a\": 1, \"a\": 1}]").is_err());
    assert!(serde_json::from_str::<NoDuplicateKeys>("{\"a\": [{\"b\": 1, \"b\": 2}]}").is_err());
    assert!(serde_json::from_str::<NoDuplicateKeys>("{\"a\": [{\"b\": 1, \"c\": 2}]}").is_ok());
}

#[test]
fn all_forms_agree() {
    let a = positions(json!([0, 0, 0, 1, 0, 0, 0])).unwrap();
    let b = positions(json!({"left_s0": 0, "s1": 0, "e0": 0, "e1": 1, "w0": 0, "w1": 0, "w2": 0})).unwrap();
    let names =
        ["right_s0", "head_pan", "left_w2", "left_w1", "left_w0", "left_e1", "left_e0", "left_s1", "left_s0"];
    let c =
        positions(json!({"name": names, "position": [9, 9, 0, 0, 0, 1, 0, 0, 0], "velocity": []})).unwrap();
    assert_eq!(a, b);
    assert_eq!(a, c);
}

#[test]
fn errors_point_at_the_element() {
    let e = positions(json!({"right_s0": 0, "s1": "x"})).unwrap_err();
    let pointers: Vec<_> = e.iter().map(|e| e.pointer.as_str()).collect();
    assert!(pointers.contains(&"/joints/right_s0"));
    assert!(pointers.contains(&"/joints/s1"));
    assert!(pointers.contains(&"/joints/w2"));
    let e = positions(json!([0, 0, 0, 3.0, 0, 0, 0])).unwrap_err();
    assert_eq!(e[0].pointer, "/joints/3");
    assert!(e[0].detail.contains("left_e1"));
    let names: Vec<String> = JOINT_NAMES.iter().map(|j| format!("left_{j}")).collect();
    let e = positions(json!({"name": names, "position": [0, 0, 0, 3.0, 0, 0, 0]})).unwrap_err();
    assert_eq!(e.len(), 1, "{e:?}");
    assert!(e[0].pointer == "/joints/position/3" && e[0].detail.contains("limits"), "{e:?}");
    let e = positions(json!({"name": ["left_s0", "left_e1"], "position": [0, 1.0]})).unwrap_err();
    assert!(
        e.iter().any(|e| e.pointer == "/joints/name" && e.detail.contains("left_w2 is missing")),
        "{e:?}"
    );
    let e = positions(json!({"name": ["left_s0"], "position": [0, 1]})).unwrap_err();
    assert_eq!(e[0].pointer, "/joints/position");
    let e = positions(json!(vec![0; 14])).unwrap_err();
    assert!(e[0].detail.contains("both"), "{e:?}");
    // A JointState's other quantities are not read but must be arrays of numbers.
    let names: Vec<String> = JOINT_NAMES.iter().map(|j| format!("left_{j}")).collect();
    let e = positions(json!({"name": names, "position": vec![0; 7], "effort": [0, "x"]})).unwrap_err();
    assert_eq!((e.len(), e[0].pointer.as_str()), (1, "/joints/effort/1"), "{e:?}");
    let e = positions(json!({"name": names, "position": vec![0; 7], "velocity": {}})).unwrap_err();
    assert_eq!((e.len(), e[0].pointer.as_str()), (1, "/joints/velocity"), "{e:?}");
}

#[test]
fn both_arms_in_every_form() {
    let robot = Robot::embedded();
    let mut fourteen = vec![0.0; 14];
    fourteen[3] = 1.0;
    fourteen[10] = 1.5;
    let read =
        |v: Value| JointInput::Json(v).both_positions(|| "/joints".into(), &robot, AngleUnit::Rad, true);
    let a = read(json!(fourteen)).unwrap();
    assert_eq!(a.left.unwrap()[3], 1.0);
    assert_eq!(a.right.unwrap()[3], 1.5);
    let b = read(json!({"left": &fourteen[..7], "right": &fourteen[7..]})).unwrap();
    assert_eq!(a, b);
    let names: Vec<String> =
        ["left", "right"].iter().flat_map(|s| JOINT_NAMES.iter().map(move |j| format!("{s}_{j}"))).collect();
    let c = read(json!({"name": names, "position": fourteen})).unwrap();
    assert_eq!(a, c);
    let only = read(json!({"right": &fourteen[7..]})).unwrap();
    assert!(only.left.is_none() && only.right.is_some());
    fourteen[10] = 9.0;
    let e = read(json!(fourteen)).unwrap_err();
    assert_eq!(e[0].pointer, "/joints/10");
}
