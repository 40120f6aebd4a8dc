from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.effort_violation import EffortViolation
    from ..models.joints_out import JointsOut


T = TypeVar("T", bound="EffortReport")


@_attrs_define
class EffortReport:
    """Torques along the path against the effort limits.

    Attributes:
        peak (JointsOut): A joint vector in a response: keyed by short name, in chain order.
        limit (JointsOut): A joint vector in a response: keyed by short name, in chain order.
        exceeded (bool): Whether any sample is above a limit.
        violations (list[EffortViolation]): Every stretch above a limit, by joint then time.
    """

    peak: JointsOut
    limit: JointsOut
    exceeded: bool
    violations: list[EffortViolation]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        peak = self.peak.to_dict()

        limit = self.limit.to_dict()

        exceeded = self.exceeded

        violations = []
        for violations_item_data in self.violations:
            violations_item = violations_item_data.to_dict()
            violations.append(violations_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "peak": peak,
                "limit": limit,
                "exceeded": exceeded,
                "violations": violations,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.effort_violation import EffortViolation  # noqa: PLC0415
        from ..models.joints_out import JointsOut  # noqa: PLC0415

        d = dict(src_dict)
        peak = JointsOut.from_dict(d.pop("peak"))

        limit = JointsOut.from_dict(d.pop("limit"))

        exceeded = d.pop("exceeded")

        violations = []
        _violations = d.pop("violations")
        for violations_item_data in _violations:
            violations_item = EffortViolation.from_dict(violations_item_data)

            violations.append(violations_item)

        effort_report = cls(
            peak=peak,
            limit=limit,
            exceeded=exceeded,
            violations=violations,
        )

        effort_report.additional_properties = d
        return effort_report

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
