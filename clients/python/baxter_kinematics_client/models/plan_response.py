from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.no_solution_reason import NoSolutionReason
from ..models.plan_status import PlanStatus
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.contact_out import ContactOut
    from ..models.plan_stats import PlanStats
    from ..models.planning_time_ms import PlanningTimeMs


T = TypeVar("T", bound="PlanResponse")


@_attrs_define
class PlanResponse:
    """The answer of one plan: the plan's fields and, when solved, `/trajectory`'s answer for the
    motion (its fields flattened in: `duration`, `times`, `positions`, `velocities`,
    `waypoint_times`, `peak_velocity`, ..., `joint_trajectory` with `include`).

        Attributes:
            arm (str): `left`, `right` or `both`.
            status (PlanStatus): How a plan ended.
            planning_time_ms (PlanningTimeMs): The stages' wall times \\[ms\\].
            stats (PlanStats): What the search did.
            reason (None | NoSolutionReason | Unset):
            detail (None | str | Unset): In words.
            colliding (list[ContactOut] | None | Unset): With `goal_in_collision`: the pairs in contact at the first IK
                solution.
            goal_index (int | None | Unset): Which of `goals` the motion reaches (with `goal_pose`: which of its collision-
                free IK
                solutions; with `goal`: 0).
            path_length (float | None | Unset): The joint-space length of the path \\[rad, or deg with `angle_unit` deg\\].
            clearance (float | None | Unset): The smallest distance \\[m\\] between any checked pair (the arms, the body,
                the head,
                obstacles, held objects) at the path's waypoints and at 8 points of each of its edges.
    """

    arm: str
    status: PlanStatus
    planning_time_ms: PlanningTimeMs
    stats: PlanStats
    reason: None | NoSolutionReason | Unset = UNSET
    detail: None | str | Unset = UNSET
    colliding: list[ContactOut] | None | Unset = UNSET
    goal_index: int | None | Unset = UNSET
    path_length: float | None | Unset = UNSET
    clearance: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        arm = self.arm

        status = self.status.value

        planning_time_ms = self.planning_time_ms.to_dict()

        stats = self.stats.to_dict()

        reason: None | str | Unset
        if isinstance(self.reason, Unset):
            reason = UNSET
        elif isinstance(self.reason, NoSolutionReason):
            reason = self.reason.value
        else:
            reason = self.reason

        detail: None | str | Unset
        if isinstance(self.detail, Unset):
            detail = UNSET
        else:
            detail = self.detail

        colliding: list[dict[str, Any]] | None | Unset
        if isinstance(self.colliding, Unset):
            colliding = UNSET
        elif isinstance(self.colliding, list):
            colliding = []
            for colliding_type_0_item_data in self.colliding:
                colliding_type_0_item = colliding_type_0_item_data.to_dict()
                colliding.append(colliding_type_0_item)

        else:
            colliding = self.colliding

        goal_index: int | None | Unset
        if isinstance(self.goal_index, Unset):
            goal_index = UNSET
        else:
            goal_index = self.goal_index

        path_length: float | None | Unset
        if isinstance(self.path_length, Unset):
            path_length = UNSET
        else:
            path_length = self.path_length

        clearance: float | None | Unset
        if isinstance(self.clearance, Unset):
            clearance = UNSET
        else:
            clearance = self.clearance

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "arm": arm,
                "status": status,
                "planning_time_ms": planning_time_ms,
                "stats": stats,
            }
        )
        if reason is not UNSET:
            field_dict["reason"] = reason
        if detail is not UNSET:
            field_dict["detail"] = detail
        if colliding is not UNSET:
            field_dict["colliding"] = colliding
        if goal_index is not UNSET:
            field_dict["goal_index"] = goal_index
        if path_length is not UNSET:
            field_dict["path_length"] = path_length
        if clearance is not UNSET:
            field_dict["clearance"] = clearance

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.contact_out import ContactOut  # noqa: PLC0415
        from ..models.plan_stats import PlanStats  # noqa: PLC0415
        from ..models.planning_time_ms import PlanningTimeMs  # noqa: PLC0415

        d = dict(src_dict)
        arm = d.pop("arm")

        status = PlanStatus(d.pop("status"))

        planning_time_ms = PlanningTimeMs.from_dict(d.pop("planning_time_ms"))

        stats = PlanStats.from_dict(d.pop("stats"))

        def _parse_reason(data: object) -> None | NoSolutionReason | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                reason_type_0 = NoSolutionReason(data)

                return reason_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | NoSolutionReason | Unset, data)

        reason = _parse_reason(d.pop("reason", UNSET))

        def _parse_detail(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        detail = _parse_detail(d.pop("detail", UNSET))

        def _parse_colliding(data: object) -> list[ContactOut] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                colliding_type_0 = []
                _colliding_type_0 = data
                for colliding_type_0_item_data in _colliding_type_0:
                    colliding_type_0_item = ContactOut.from_dict(colliding_type_0_item_data)

                    colliding_type_0.append(colliding_type_0_item)

                return colliding_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[ContactOut] | None | Unset, data)

        colliding = _parse_colliding(d.pop("colliding", UNSET))

        def _parse_goal_index(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        goal_index = _parse_goal_index(d.pop("goal_index", UNSET))

        def _parse_path_length(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        path_length = _parse_path_length(d.pop("path_length", UNSET))

        def _parse_clearance(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        clearance = _parse_clearance(d.pop("clearance", UNSET))

        plan_response = cls(
            arm=arm,
            status=status,
            planning_time_ms=planning_time_ms,
            stats=stats,
            reason=reason,
            detail=detail,
            colliding=colliding,
            goal_index=goal_index,
            path_length=path_length,
            clearance=clearance,
        )

        plan_response.additional_properties = d
        return plan_response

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
