//! Serialising a [`unseam_geom::Point`] (kurbo is built without its serde feature) as `[x, y]`.

use serde::Serializer;

/// `#[serde(serialize_with = "crate::serde_point::xy")]`: a point as the array `[x, y]`.
pub(crate) fn xy<S: Serializer>(p: &unseam_geom::Point, s: S) -> Result<S::Ok, S::Error> {
    serde::Serialize::serialize(&[p.x, p.y], s)
}
