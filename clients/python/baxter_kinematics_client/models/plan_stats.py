from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="PlanStats")


@_attrs_define
class PlanStats:
    """What the search did.

    Attributes:
        iterations (int): Extensions of the search.
        nodes (int): Nodes of its trees.
        configurations_checked (int): Configurations tested for collision.
        shrunk_blends (int): Blends shrunk because they would have touched.
    """

    iterations: int
    nodes: int
    configurations_checked: int
    shrunk_blends: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        iterations = self.iterations

        nodes = self.nodes

        configurations_checked = self.configurations_checked

        shrunk_blends = self.shrunk_blends

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "iterations": iterations,
                "nodes": nodes,
                "configurations_checked": configurations_checked,
                "shrunk_blends": shrunk_blends,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        iterations = d.pop("iterations")

        nodes = d.pop("nodes")

        configurations_checked = d.pop("configurations_checked")

        shrunk_blends = d.pop("shrunk_blends")

        plan_stats = cls(
            iterations=iterations,
            nodes=nodes,
            configurations_checked=configurations_checked,
            shrunk_blends=shrunk_blends,
        )

        plan_stats.additional_properties = d
        return plan_stats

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
