from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.dh_row_info import DhRowInfo


T = TypeVar("T", bound="DhTables")


@_attrs_define
class DhTables:
    """The DH tables (frame 0 = the shoulder frame, frame 7 = the hand).

    Attributes:
        paper (list[DhRowInfo]): The seed paper's table, sign-corrected, with its own lengths (`"model": "dh"`).
        exact (list[DhRowInfo]): The exact table of the URDF geometry (reproduces `"model": "urdf"` to ~1e-11).
    """

    paper: list[DhRowInfo]
    exact: list[DhRowInfo]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        paper = []
        for paper_item_data in self.paper:
            paper_item = paper_item_data.to_dict()
            paper.append(paper_item)

        exact = []
        for exact_item_data in self.exact:
            exact_item = exact_item_data.to_dict()
            exact.append(exact_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "paper": paper,
                "exact": exact,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.dh_row_info import DhRowInfo  # noqa: PLC0415

        d = dict(src_dict)
        paper = []
        _paper = d.pop("paper")
        for paper_item_data in _paper:
            paper_item = DhRowInfo.from_dict(paper_item_data)

            paper.append(paper_item)

        exact = []
        _exact = d.pop("exact")
        for exact_item_data in _exact:
            exact_item = DhRowInfo.from_dict(exact_item_data)

            exact.append(exact_item)

        dh_tables = cls(
            paper=paper,
            exact=exact,
        )

        dh_tables.additional_properties = d
        return dh_tables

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
