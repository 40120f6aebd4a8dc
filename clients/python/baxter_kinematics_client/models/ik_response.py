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
    from ..models.ik_closest_out import IkClosestOut
    from ..models.ik_result import IkResult
    from ..models.ik_solution_out import IkSolutionOut
    from ..models.units import Units


T = TypeVar("T", bound="IkResponse")


@_attrs_define
class IkResponse:
    """The answer to an inverse kinematics request.

    Attributes:
        arm (ArmName): Which arm.
        frame (FrameName): The frame poses are expressed in.
        model (ModelName): The kinematic model.
        method (IkMethod): The solver.
        mode (IkModeName): What the end-effector must match.
        units (Units): Units used in a response.
        status (IkStatusName | None | Unset):
        solutions (list[IkSolutionOut] | None | Unset): Single request: the solutions.
        closest (IkClosestOut | None | Unset):
        results (list[IkResult] | None | Unset): Batch request: one result per target, in order.
    """

    arm: ArmName
    frame: FrameName
    model: ModelName
    method: IkMethod
    mode: IkModeName
    units: Units
    status: IkStatusName | None | Unset = UNSET
    solutions: list[IkSolutionOut] | None | Unset = UNSET
    closest: IkClosestOut | None | Unset = UNSET
    results: list[IkResult] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.ik_closest_out import IkClosestOut  # noqa: PLC0415

        arm = self.arm.value

        frame = self.frame.value

        model = self.model.value

        method = self.method.value

        mode = self.mode.value

        units = self.units.to_dict()

        status: None | str | Unset
        if isinstance(self.status, Unset):
            status = UNSET
        elif isinstance(self.status, IkStatusName):
            status = self.status.value
        else:
            status = self.status

        solutions: list[dict[str, Any]] | None | Unset
        if isinstance(self.solutions, Unset):
            solutions = UNSET
        elif isinstance(self.solutions, list):
            solutions = []
            for solutions_type_0_item_data in self.solutions:
                solutions_type_0_item = solutions_type_0_item_data.to_dict()
                solutions.append(solutions_type_0_item)

        else:
            solutions = self.solutions

        closest: dict[str, Any] | None | Unset
        if isinstance(self.closest, Unset):
            closest = UNSET
        elif isinstance(self.closest, IkClosestOut):
            closest = self.closest.to_dict()
        else:
            closest = self.closest

        results: list[dict[str, Any]] | None | Unset
        if isinstance(self.results, Unset):
            results = UNSET
        elif isinstance(self.results, list):
            results = []
            for results_type_0_item_data in self.results:
                results_type_0_item = results_type_0_item_data.to_dict()
                results.append(results_type_0_item)

        else:
            results = self.results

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
            }
        )
        if status is not UNSET:
            field_dict["status"] = status
        if solutions is not UNSET:
            field_dict["solutions"] = solutions
        if closest is not UNSET:
            field_dict["closest"] = closest
        if results is not UNSET:
            field_dict["results"] = results

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.ik_closest_out import IkClosestOut  # noqa: PLC0415
        from ..models.ik_result import IkResult  # noqa: PLC0415
        from ..models.ik_solution_out import IkSolutionOut  # noqa: PLC0415
        from ..models.units import Units  # noqa: PLC0415

        d = dict(src_dict)
        arm = ArmName(d.pop("arm"))

        frame = FrameName(d.pop("frame"))

        model = ModelName(d.pop("model"))

        method = IkMethod(d.pop("method"))

        mode = IkModeName(d.pop("mode"))

        units = Units.from_dict(d.pop("units"))

        def _parse_status(data: object) -> IkStatusName | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                status_type_0 = IkStatusName(data)

                return status_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(IkStatusName | None | Unset, data)

        status = _parse_status(d.pop("status", UNSET))

        def _parse_solutions(data: object) -> list[IkSolutionOut] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                solutions_type_0 = []
                _solutions_type_0 = data
                for solutions_type_0_item_data in _solutions_type_0:
                    solutions_type_0_item = IkSolutionOut.from_dict(solutions_type_0_item_data)

                    solutions_type_0.append(solutions_type_0_item)

                return solutions_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[IkSolutionOut] | None | Unset, data)

        solutions = _parse_solutions(d.pop("solutions", UNSET))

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

        def _parse_results(data: object) -> list[IkResult] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                results_type_0 = []
                _results_type_0 = data
                for results_type_0_item_data in _results_type_0:
                    results_type_0_item = IkResult.from_dict(results_type_0_item_data)

                    results_type_0.append(results_type_0_item)

                return results_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[IkResult] | None | Unset, data)

        results = _parse_results(d.pop("results", UNSET))

        ik_response = cls(
            arm=arm,
            frame=frame,
            model=model,
            method=method,
            mode=mode,
            units=units,
            status=status,
            solutions=solutions,
            closest=closest,
            results=results,
        )

        ik_response.additional_properties = d
        return ik_response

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
