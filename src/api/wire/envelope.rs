//! The one single-or-batch envelope, for requests ([`Problems`]) and answers ([`Answer`]).
//!
//! A request gives one problem (`joints`, `target`, or a problem's fields at the top level) or
//! a batch (`configurations`, `targets`); [`Problems::select`] checks that exactly one is given
//! and that the batch is within the server's cap, and keeps the pointer of every problem. The
//! answer is `{<head>, <result fields>}` for one problem and `{<head>, "results": [...]}` for a
//! batch: [`Answer`] of the endpoint's head (what it echoes) and its result type.

use std::borrow::Cow;

use serde::{Deserialize, Serialize};
use utoipa::openapi::schema::{AllOfBuilder, ArrayBuilder, ObjectBuilder, OneOfBuilder, Schema};
use utoipa::openapi::{Ref, RefOr};
use utoipa::{PartialSchema, ToSchema};

use crate::api::error::{ApiError, Errors, FieldError};

/// The names of a request's two forms.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Names {
    /// The single problem's field (`joints`, `target`).
    pub single: &'static str,
    /// The pointer of the single problem: `/joints`, or `""` where its fields are at the top level.
    pub single_pointer: &'static str,
    /// The batch's field (`configurations`, `targets`).
    pub batch: &'static str,
}

impl Names {
    /// `joints` or `configurations`, the joint vector being the problem.
    pub const JOINTS: Names = Names { single: "joints", single_pointer: "/joints", batch: "configurations" };
    /// `joints` (and its companion fields at the top level) or `configurations` of objects.
    pub const FIELDS: Names = Names { single: "joints", single_pointer: "", batch: "configurations" };
    /// `target` or `targets`.
    pub const TARGETS: Names = Names { single: "target", single_pointer: "/target", batch: "targets" };
}

/// The problems of a request, in order, each with the pointer to where it was given.
#[derive(Clone, Debug, PartialEq)]
pub struct Problems<T> {
    /// The problems (one for a single request).
    pub items: Vec<T>,
    /// Whether the request gave a batch.
    pub is_batch: bool,
    names: Names,
}

impl<T> Problems<T> {
    /// Picks the single problem or the batch: exactly one must be given, and a batch must have
    /// between 1 and `max_batch` items.
    pub fn select(
        single: Option<T>,
        batch: Option<Vec<T>>,
        names: Names,
        max_batch: usize,
    ) -> Result<Self, ApiError> {
        let (single_name, batch_name) = (names.single, names.batch);
        match (single, batch) {
            (Some(_), Some(_)) => Err(ApiError::invalid_field(
                "",
                format!(
                    "give either \"{single_name}\" (one problem) or \"{batch_name}\" (a batch), not both"
                ),
            )),
            (None, None) => Err(ApiError::invalid_field(
                "",
                format!("the request needs \"{single_name}\" (one problem) or \"{batch_name}\" (a batch)"),
            )),
            (Some(one), None) => Ok(Self { items: vec![one], is_batch: false, names }),
            (None, Some(items)) => {
                check_batch_len(items.len(), batch_name, max_batch)?;
                Ok(Self { items, is_batch: true, names })
            }
        }
    }

    /// Validates every problem with `f(pointer, item)`, collecting every error in `errors`; the
    /// problems that failed are dropped (the request fails as a whole when `errors` is checked).
    /// The pointer is built only when asked for ([`Pointer::get`]): a valid batch builds none.
    pub fn validate<U>(
        self,
        errors: &mut Errors,
        mut f: impl FnMut(Pointer, T) -> Result<U, Vec<FieldError>>,
    ) -> Problems<U> {
        let (is_batch, names) = (self.is_batch, self.names);
        let items = self
            .items
            .into_iter()
            .enumerate()
            .filter_map(|(index, t)| errors.take(f(Pointer { is_batch, names, index }, t)))
            .collect();
        Problems { items, is_batch, names }
    }

    /// The number of problems.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// The answer's body for `results`, one per problem in order.
    pub fn answer<R>(&self, mut results: Vec<R>) -> Result<OneOrMany<R>, ApiError> {
        if self.is_batch {
            Ok(OneOrMany::Many { results })
        } else {
            results.pop().map(OneOrMany::One).ok_or_else(ApiError::internal)
        }
    }
}

/// Adds to the document what the request schemas cannot say field by field: exactly one of
/// `joints` and `configurations` in every request that takes either (the rule
/// [`Problems::select`] enforces; `IkRequest`'s targets are documented by `ik`).
pub(crate) fn document(components: &mut utoipa::openapi::Components) {
    use super::schema::{one_of, required_without, with_all_of};
    let Names { single, batch, .. } = Names::JOINTS;
    for name in ["FkRequest", "JacobianRequest", "VelocityRequest", "DynamicsRequest", "CollisionRequest"] {
        let exactly_one =
            one_of(vec![required_without(&[single], &[batch]), required_without(&[batch], &[single])]);
        with_all_of(components, name, exactly_one);
    }
}

/// Where a problem was given, as a JSON pointer built on demand.
#[derive(Clone, Copy, Debug)]
pub struct Pointer {
    is_batch: bool,
    names: Names,
    index: usize,
}

impl Pointer {
    /// `/configurations/3`, or the single problem's pointer (`/joints`, or `""` for top-level fields).
    pub fn get(self) -> String {
        if self.is_batch {
            format!("/{}/{}", self.names.batch, self.index)
        } else {
            self.names.single_pointer.to_string()
        }
    }

    /// The pointer of the field `name` of this problem (`/configurations/3/joint_velocities`, or
    /// `/joint_velocities` for a single problem given at the top level).
    pub fn field(self, name: &str) -> String {
        super::pointer::join(&self.get(), name)
    }
}

/// Checks that the batch `batch_name` of `len` items has between 1 and `max_batch` of them.
pub fn check_batch_len(len: usize, batch_name: &str, max_batch: usize) -> Result<(), ApiError> {
    if len == 0 {
        return Err(ApiError::invalid_field(format!("/{batch_name}"), "a batch needs at least one item"));
    }
    if len > max_batch {
        return Err(ApiError::invalid_field(
            format!("/{batch_name}"),
            format!("a batch holds at most {max_batch} items (the server's cap), found {len}"),
        ));
    }
    Ok(())
}

/// An answer's body: one problem's result fields, or a batch's `results`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum OneOrMany<R> {
    /// A batch: `"results": [...]`, in the request's order.
    Many {
        /// One result per problem.
        results: Vec<R>,
    },
    /// One problem: its result's fields.
    One(R),
}

/// The head of an answer: what it echoes (`arm`, `frame`, `units` …); names the answer's schema.
pub trait Head {
    /// The name of the answer's schema in the OpenAPI document (`FkResponse` …).
    const ANSWER: &'static str;
}

/// An answer: the head's fields, then one result's fields or the batch's `results`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Answer<H, R> {
    /// What the answer echoes.
    #[serde(flatten)]
    pub head: H,
    /// The result or results.
    #[serde(flatten)]
    pub body: OneOrMany<R>,
}

/// The component names of an answer's two shapes: `FkSingleResponse` and `FkBatchResponse` for
/// `FkResponse`. Each shape is a named component, and the answer a `oneOf` of references to them:
/// code generators (openapi-python-client) make a typed model of each, where an inline `allOf`
/// inside a `oneOf` is beyond them.
fn shape_names(answer: &str) -> (String, String) {
    let stem = answer.strip_suffix("Response").unwrap_or(answer);
    (format!("{stem}SingleResponse"), format!("{stem}BatchResponse"))
}

impl<H: Head + ToSchema, R: ToSchema> PartialSchema for Answer<H, R> {
    fn schema() -> RefOr<Schema> {
        let (single, batch) = shape_names(H::ANSWER);
        OneOfBuilder::new().item(Ref::from_schema_name(single)).item(Ref::from_schema_name(batch)).into()
    }
}

impl<H: Head + ToSchema, R: ToSchema> ToSchema for Answer<H, R> {
    fn name() -> Cow<'static, str> {
        Cow::Borrowed(H::ANSWER)
    }

    fn schemas(schemas: &mut Vec<(String, RefOr<Schema>)>) {
        let head = || Ref::from_schema_name(H::name());
        let result = || Ref::from_schema_name(R::name());
        let results = ObjectBuilder::new()
            .property(
                "results",
                ArrayBuilder::new().items(result()).description(Some("One result per problem, in order")),
            )
            .required("results");
        let (single, batch) = shape_names(H::ANSWER);
        let one = AllOfBuilder::new().item(head()).item(result()).description(Some("One problem"));
        let many = AllOfBuilder::new().item(head()).item(results).description(Some("A batch"));
        schemas.push((single, one.into()));
        schemas.push((batch, many.into()));
        schemas.push((H::name().into_owned(), H::schema()));
        H::schemas(schemas);
        schemas.push((R::name().into_owned(), R::schema()));
        R::schemas(schemas);
    }
}
