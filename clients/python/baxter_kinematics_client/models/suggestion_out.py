from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.joints_out import JointsOut


T = TypeVar("T", bound="SuggestionOut")


@_attrs_define
class SuggestionOut:
    """A pose to measure next.

    Attributes:
        joints (JointsOut): A joint vector in a response: keyed by short name, in chain order.
        gain (float): What it adds: the rise of `log det` of the information matrix (nats).
    """

    joints: JointsOut
    gain: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        joints = self.joints.to_dict()

        gain = self.gain

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "joints": joints,
                "gain": gain,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joints_out import JointsOut  # noqa: PLC0415

        d = dict(src_dict)
        joints = JointsOut.from_dict(d.pop("joints"))

        gain = d.pop("gain")

        suggestion_out = cls(
            joints=joints,
            gain=gain,
        )

        suggestion_out.additional_properties = d
        return suggestion_out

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
