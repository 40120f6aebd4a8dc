from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.joints_out import JointsOut


T = TypeVar("T", bound="HoldOut")


@_attrs_define
class HoldOut:
    """Whether torque-limited gravity compensation can hold the initial pose.

    Attributes:
        holds (bool): Whether every joint's gravity torque is within its effort limit.
        needed (JointsOut): A joint vector in a response: keyed by short name, in chain order.
        short (list[str]): The joints that need more than their effort limit.
    """

    holds: bool
    needed: JointsOut
    short: list[str]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        holds = self.holds

        needed = self.needed.to_dict()

        short = self.short

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "holds": holds,
                "needed": needed,
                "short": short,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joints_out import JointsOut  # noqa: PLC0415

        d = dict(src_dict)
        holds = d.pop("holds")

        needed = JointsOut.from_dict(d.pop("needed"))

        short = cast(list[str], d.pop("short"))

        hold_out = cls(
            holds=holds,
            needed=needed,
            short=short,
        )

        hold_out.additional_properties = d
        return hold_out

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
