//! Constraints between fields that a request's derived OpenAPI schema cannot express field by
//! field ("exactly one of", "at most one of"), added to the document by each endpoint's
//! `document` function. Only what the server enforces with a 422 goes here, so that generated
//! clients and contract fuzzers see the same rules as the validation.

use utoipa::openapi::schema::{AllOfBuilder, AnyOfBuilder, ObjectBuilder, OneOfBuilder, Schema};
use utoipa::openapi::{Components, RefOr};

/// An object schema that only requires `fields`.
pub fn required(fields: &[&str]) -> RefOr<Schema> {
    let mut b = ObjectBuilder::new();
    for f in fields {
        b = b.required(*f);
    }
    RefOr::T(Schema::Object(b.build()))
}

/// An object schema that requires `fields` and allows each of `absent` only as `null` (the server
/// reads a `null` optional field as left out): an "exactly one of" branch that a generator of
/// examples cannot combine with another branch.
pub fn required_without(fields: &[&str], absent: &[&str]) -> RefOr<Schema> {
    use utoipa::openapi::schema::{SchemaType, Type};
    let mut b = ObjectBuilder::new();
    for f in fields {
        b = b.required(*f);
    }
    for a in absent {
        b = b.property(*a, ObjectBuilder::new().schema_type(SchemaType::Type(Type::Null)));
    }
    RefOr::T(Schema::Object(b.build()))
}

/// A string schema of one of `values`, described by `description`: for a field kept a `String` in
/// Rust (so that a wrong value is answered with the field's own message) whose values are fixed.
pub fn string_enum(values: &[&str], description: &str) -> RefOr<Schema> {
    use utoipa::openapi::schema::{SchemaType, Type};
    let b = ObjectBuilder::new()
        .schema_type(SchemaType::Type(Type::String))
        .enum_values(Some(values.iter().copied()))
        .description(Some(description));
    RefOr::T(Schema::Object(b.build()))
}

/// `schema` (a type's own, such as a string enum's derived schema) with `description` instead of
/// its own: for a field whose doc says more than its type's.
pub fn described(schema: RefOr<Schema>, description: &str) -> RefOr<Schema> {
    match schema {
        RefOr::T(Schema::Object(mut o)) => {
            o.description = Some(description.to_string());
            RefOr::T(Schema::Object(o))
        }
        other => other,
    }
}

/// An object schema that says only what its property `name` must be.
pub fn property(name: &str, schema: RefOr<Schema>) -> RefOr<Schema> {
    RefOr::T(Schema::Object(ObjectBuilder::new().property(name, schema).build()))
}

/// An object schema of at most `n` properties.
pub fn at_most_properties(n: usize) -> RefOr<Schema> {
    RefOr::T(Schema::Object(ObjectBuilder::new().max_properties(Some(n)).build()))
}

/// Exactly one of `items`.
pub fn one_of(items: Vec<RefOr<Schema>>) -> RefOr<Schema> {
    let mut b = OneOfBuilder::new();
    for i in items {
        b = b.item(i);
    }
    RefOr::T(Schema::OneOf(b.build()))
}

/// At least one of `items`.
pub fn any_of(items: Vec<RefOr<Schema>>) -> RefOr<Schema> {
    let mut b = AnyOfBuilder::new();
    for i in items {
        b = b.item(i);
    }
    RefOr::T(Schema::AnyOf(b.build()))
}

/// Adds `constraint` to the component schema `name`: into its `allOf`, or by wrapping it in one.
pub fn with_all_of(components: &mut Components, name: &str, constraint: RefOr<Schema>) {
    let Some(RefOr::T(schema)) = components.schemas.get_mut(name) else {
        panic!("the OpenAPI document has no schema {name}");
    };
    match schema {
        Schema::AllOf(all) => all.items.push(constraint),
        other => {
            let original = std::mem::replace(other, Schema::Object(ObjectBuilder::new().build()));
            let description = match &original {
                Schema::Object(o) => o.description.clone(),
                _ => None,
            };
            *other = Schema::AllOf(
                AllOfBuilder::new()
                    .item(RefOr::T(original))
                    .item(constraint)
                    .description(description)
                    .build(),
            );
        }
    }
}
