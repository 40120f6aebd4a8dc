from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.joints_out import JointsOut


T = TypeVar("T", bound="SmoothingOut")


@_attrs_define
class SmoothingOut:
    """The smoothing of a jerk-limited time-optimal trajectory.

    Attributes:
        jerk_limit (JointsOut): A joint vector in a response: keyed by short name, in chain order.
        window (float): The averaging window `τ` \\[s\\].
        added_duration (float): Duration added to the time-optimal one \\[s\\] (`τ` per rest-to-rest piece).
        max_path_deviation (float): Bound on the distance of every sample from the blended path (angle unit, joint-space
            Euclidean norm).
    """

    jerk_limit: JointsOut
    window: float
    added_duration: float
    max_path_deviation: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        jerk_limit = self.jerk_limit.to_dict()

        window = self.window

        added_duration = self.added_duration

        max_path_deviation = self.max_path_deviation

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "jerk_limit": jerk_limit,
                "window": window,
                "added_duration": added_duration,
                "max_path_deviation": max_path_deviation,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joints_out import JointsOut  # noqa: PLC0415

        d = dict(src_dict)
        jerk_limit = JointsOut.from_dict(d.pop("jerk_limit"))

        window = d.pop("window")

        added_duration = d.pop("added_duration")

        max_path_deviation = d.pop("max_path_deviation")

        smoothing_out = cls(
            jerk_limit=jerk_limit,
            window=window,
            added_duration=added_duration,
            max_path_deviation=max_path_deviation,
        )

        smoothing_out.additional_properties = d
        return smoothing_out

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
