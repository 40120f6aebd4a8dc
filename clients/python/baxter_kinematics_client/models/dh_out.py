from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.dh_row_out import DhRowOut
    from ..models.origin import Origin


T = TypeVar("T", bound="DhOut")


@_attrs_define
class DhOut:
    """The calibrated arm as a standard DH table: `x_base_hand = shoulder · A_1 ⋯ A_7 · hand`, with
    `A_i = Rz(q_i + θoff_i) · Tz(d_i) · Tx(a_i) · Rx(α_i)`.

        Attributes:
            shoulder (Origin): A joint origin, mount or hand placement: URDF `<origin>` numbers.
            rows (list[DhRowOut]): The rows, s0 … w2.
            hand (Origin): A joint origin, mount or hand placement: URDF `<origin>` numbers.
    """

    shoulder: Origin
    rows: list[DhRowOut]
    hand: Origin
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        shoulder = self.shoulder.to_dict()

        rows = []
        for rows_item_data in self.rows:
            rows_item = rows_item_data.to_dict()
            rows.append(rows_item)

        hand = self.hand.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "shoulder": shoulder,
                "rows": rows,
                "hand": hand,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.dh_row_out import DhRowOut  # noqa: PLC0415
        from ..models.origin import Origin  # noqa: PLC0415

        d = dict(src_dict)
        shoulder = Origin.from_dict(d.pop("shoulder"))

        rows = []
        _rows = d.pop("rows")
        for rows_item_data in _rows:
            rows_item = DhRowOut.from_dict(rows_item_data)

            rows.append(rows_item)

        hand = Origin.from_dict(d.pop("hand"))

        dh_out = cls(
            shoulder=shoulder,
            rows=rows,
            hand=hand,
        )

        dh_out.additional_properties = d
        return dh_out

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
