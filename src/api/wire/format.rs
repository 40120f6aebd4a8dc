//! The one output-format module: what an answer is (JSON or a picture), chosen by the request's
//! `format` field, else by the `Accept` header with q-values (RFC 9110 §12.5.1); 406 when
//! `Accept` names nothing the endpoint offers.
//!
//! Adding a format (`csv` next): a variant of [`OutputFormat`], its media types in
//! [`OutputFormat::media_type`] and [`OutputFormat::from_media_range`], and the endpoint lists it
//! in the formats it offers.

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use crate::api::error::ApiError;
use crate::plot::ImageFormat;

/// The representation of an answer.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum OutputFormat {
    /// The numbers as JSON (the default unless `Accept` asks for another offered type).
    #[default]
    Json,
    /// A figure as `image/svg+xml`.
    Svg,
    /// A figure as `image/png`.
    Png,
}

/// JSON, SVG or PNG: what the endpoints with pictures offer.
pub const JSON_OR_PICTURE: &[OutputFormat] = &[OutputFormat::Json, OutputFormat::Svg, OutputFormat::Png];

impl OutputFormat {
    /// The media type of the answer.
    pub fn media_type(self) -> &'static str {
        match self {
            OutputFormat::Json => "application/json",
            OutputFormat::Svg => "image/svg+xml",
            OutputFormat::Png => "image/png",
        }
    }

    /// The format a media range of `Accept` asks for, if any; `image/*` is PNG.
    pub fn from_media_range(range: &str) -> Option<OutputFormat> {
        match range.to_ascii_lowercase().as_str() {
            "application/json" | "application/*" | "*/*" => Some(OutputFormat::Json),
            "image/svg+xml" => Some(OutputFormat::Svg),
            "image/png" | "image/*" => Some(OutputFormat::Png),
            _ => None,
        }
    }

    /// The picture format of an image answer (`None` for JSON).
    pub fn image(self) -> Option<ImageFormat> {
        match self {
            OutputFormat::Json => None,
            OutputFormat::Svg => Some(ImageFormat::Svg),
            OutputFormat::Png => Some(ImageFormat::Png),
        }
    }
}

/// The answer's format among `offered`: `format` if given, else the first offered type of
/// `Accept` by preference (`q`, then order), else JSON; `None` when `Accept` names only types
/// not offered.
pub fn negotiate(
    format: Option<OutputFormat>,
    accept: Option<&str>,
    offered: &[OutputFormat],
) -> Option<OutputFormat> {
    if let Some(f) = format {
        return Some(f);
    }
    let accept = match accept.map(str::trim) {
        None | Some("") => return Some(OutputFormat::Json),
        Some(a) => a,
    };
    let mut ranges: Vec<(f64, usize, &str)> = accept
        .split(',')
        .enumerate()
        .filter_map(|(i, part)| {
            let mut pieces = part.split(';');
            let media = pieces.next()?.trim();
            let q = pieces
                .filter_map(|p| p.trim().strip_prefix("q=").and_then(|v| v.trim().parse::<f64>().ok()))
                .next()
                .unwrap_or(1.0);
            (q > 0.0 && !media.is_empty()).then_some((q, i, media))
        })
        .collect();
    ranges.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    ranges
        .iter()
        .find_map(|(_, _, media)| OutputFormat::from_media_range(media).filter(|f| offered.contains(f)))
}

/// [`negotiate`], or the 406 problem naming what the endpoint offers.
pub fn choose(
    format: Option<OutputFormat>,
    accept: Option<&str>,
    offered: &[OutputFormat],
) -> Result<OutputFormat, ApiError> {
    negotiate(format, accept, offered).ok_or_else(|| {
        let types: Vec<&str> = offered.iter().map(|f| f.media_type()).collect();
        ApiError::not_acceptable(format!("this endpoint answers {}", types.join(", ")))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn format_follows_the_field_then_accept() {
        use OutputFormat::*;
        let n = |f, a| negotiate(f, a, JSON_OR_PICTURE);
        assert_eq!(n(Some(Png), Some("application/json")), Some(Png));
        assert_eq!(n(None, None), Some(Json));
        assert_eq!(n(None, Some("")), Some(Json));
        assert_eq!(n(None, Some("*/*")), Some(Json));
        assert_eq!(n(None, Some("image/svg+xml")), Some(Svg));
        assert_eq!(n(None, Some("image/png")), Some(Png));
        assert_eq!(n(None, Some("text/html, image/png;q=0.5, image/svg+xml;q=0.9")), Some(Svg));
        assert_eq!(n(None, Some("image/svg+xml;q=0, image/png")), Some(Png));
        assert_eq!(n(None, Some("text/html, application/xhtml+xml;q=0.9, */*;q=0.8")), Some(Json));
        assert_eq!(n(None, Some("text/html")), None);
        assert_eq!(negotiate(None, Some("image/png"), &[Json]), None);
        assert_eq!(choose(None, Some("text/html"), JSON_OR_PICTURE).unwrap_err().status.as_u16(), 406);
    }
}
