from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.arm_name import ArmName
from ..models.frame_name import FrameName
from ..models.ik_method import IkMethod
from ..models.ik_mode_name import IkModeName
from ..models.ik_status_name import IkStatusName
from ..models.model_name import ModelName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.branches_out import BranchesOut
    from ..models.contact_out import ContactOut
    from ..models.ik_closest_out import IkClosestOut
    from ..models.ik_solution_out import IkSolutionOut
    from ..models.units import Units


T = TypeVar("T", bound="IkSingleResponse")


@_attrs_define
class IkSingleResponse:
    """One problem

    Attributes:
        arm (ArmName): Which arm a request is for (`both`: see [`ArmSelection`]); answers echo it.
        frame (FrameName): The frame poses are expressed in.
        model (ModelName): The kinematic model.
        method (IkMethod): The solver.
        mode (IkModeName): What the end-effector must match.
        units (Units): Units used in a response.
        status (IkStatusName): How the search for one target ended.
        solutions (list[IkSolutionOut]): Solutions, nearest to the seed first (geometric without refine: every branch
            inside the
            limits, with its true error).
        closest (IkClosestOut | None | Unset):
        branches (BranchesOut | None | Unset):
        reason (None | str | Unset): Why there is no solution, where it is known: `out_of_reach` (the target is farther
            from
            the shoulder than the arm can ever reach; `detail` says by how much), or, with
            `avoid_collisions`, `collision` (solutions were found but every one collides).
        detail (None | str | Unset): With `reason`: why, in words (for `out_of_reach`, the target's distance from the
            shoulder,
            the arm's reach and the difference, in m).
        colliding (list[ContactOut] | None | Unset): With `"reason": "collision"`: the pairs in contact of the first
            solution rejected.
        rejected_solutions (int | None | Unset): With `avoid_collisions`: converged solutions rejected because they
            collide.
    """

    arm: ArmName
    frame: FrameName
    model: ModelName
    method: IkMethod
    mode: IkModeName
    units: Units
    status: IkStatusName
    solutions: list[IkSolutionOut]
    closest: IkClosestOut | None | Unset = UNSET
    branches: BranchesOut | None | Unset = UNSET
    reason: None | str | Unset = UNSET
    detail: None | str | Unset = UNSET
    colliding: list[ContactOut] | None | Unset = UNSET
    rejected_solutions: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.branches_out import BranchesOut  # noqa: PLC0415
        from ..models.ik_closest_out import IkClosestOut  # noqa: PLC0415

        arm = self.arm.value

        frame = self.frame.value

        model = self.model.value

        method = self.method.value

        mode = self.mode.value

        units = self.units.to_dict()

        status = self.status.value

        solutions = []
        for solutions_item_data in self.solutions:
            solutions_item = solutions_item_data.to_dict()
            solutions.append(solutions_item)

        closest: dict[str, Any] | None | Unset
        if isinstance(self.closest, Unset):
            closest = UNSET
        elif isinstance(self.closest, IkClosestOut):
            closest = self.closest.to_dict()
        else:
            closest = self.closest

        branches: dict[str, Any] | None | Unset
        if isinstance(self.branches, Unset):
            branches = UNSET
        elif isinstance(self.branches, BranchesOut):
            branches = self.branches.to_dict()
        else:
            branches = self.branches

        reason: None | str | Unset
        if isinstance(self.reason, Unset):
            reason = UNSET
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

        rejected_solutions: int | None | Unset
        if isinstance(self.rejected_solutions, Unset):
            rejected_solutions = UNSET
        else:
            rejected_solutions = self.rejected_solutions

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "arm": arm,
                "frame": frame,
                "model": model,
                "method": method,
                "mode": mode,
                "units": units,
                "status": status,
                "solutions": solutions,
            }
        )
        if closest is not UNSET:
            field_dict["closest"] = closest
        if branches is not UNSET:
            field_dict["branches"] = branches
        if reason is not UNSET:
            field_dict["reason"] = reason
        if detail is not UNSET:
            field_dict["detail"] = detail
        if colliding is not UNSET:
            field_dict["colliding"] = colliding
        if rejected_solutions is not UNSET:
            field_dict["rejected_solutions"] = rejected_solutions

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.branches_out import BranchesOut  # noqa: PLC0415
        from ..models.contact_out import ContactOut  # noqa: PLC0415
        from ..models.ik_closest_out import IkClosestOut  # noqa: PLC0415
        from ..models.ik_solution_out import IkSolutionOut  # noqa: PLC0415
        from ..models.units import Units  # noqa: PLC0415

        d = dict(src_dict)
        arm = ArmName(d.pop("arm"))

        frame = FrameName(d.pop("frame"))

        model = ModelName(d.pop("model"))

        method = IkMethod(d.pop("method"))

        mode = IkModeName(d.pop("mode"))

        units = Units.from_dict(d.pop("units"))

        status = IkStatusName(d.pop("status"))

        solutions = []
        _solutions = d.pop("solutions")
        for solutions_item_data in _solutions:
            solutions_item = IkSolutionOut.from_dict(solutions_item_data)

            solutions.append(solutions_item)

        def _parse_closest(data: object) -> IkClosestOut | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                closest_type_0 = IkClosestOut.from_dict(data)

                return closest_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(IkClosestOut | None | Unset, data)

        closest = _parse_closest(d.pop("closest", UNSET))

        def _parse_branches(data: object) -> BranchesOut | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                branches_type_0 = BranchesOut.from_dict(data)

                return branches_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BranchesOut | None | Unset, data)

        branches = _parse_branches(d.pop("branches", UNSET))

        def _parse_reason(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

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

        def _parse_rejected_solutions(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        rejected_solutions = _parse_rejected_solutions(d.pop("rejected_solutions", UNSET))

        ik_single_response = cls(
            arm=arm,
            frame=frame,
            model=model,
            method=method,
            mode=mode,
            units=units,
            status=status,
            solutions=solutions,
            closest=closest,
            branches=branches,
            reason=reason,
            detail=detail,
            colliding=colliding,
            rejected_solutions=rejected_solutions,
        )

        ik_single_response.additional_properties = d
        return ik_single_response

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
