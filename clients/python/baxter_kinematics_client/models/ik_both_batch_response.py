from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.both_arms_name import BothArmsName
from ..models.frame_name import FrameName
from ..models.ik_method import IkMethod
from ..models.ik_mode_name import IkModeName
from ..models.model_name import ModelName

if TYPE_CHECKING:
    from ..models.ik_both_result import IkBothResult
    from ..models.units import Units


T = TypeVar("T", bound="IkBothBatchResponse")


@_attrs_define
class IkBothBatchResponse:
    """A batch

    Attributes:
        arm (BothArmsName): The `arm` a both-arm answer echoes: always `both` (its own type, so that the OpenAPI
            document
            tells a both-arm answer from a one-arm one).
        frame (FrameName): The frame poses are expressed in.
        model (ModelName): The kinematic model.
        method (IkMethod): The solver.
        mode (IkModeName): What the end-effector must match.
        units (Units): Units used in a response.
        results (list[IkBothResult]): One result per problem, in order
    """

    arm: BothArmsName
    frame: FrameName
    model: ModelName
    method: IkMethod
    mode: IkModeName
    units: Units
    results: list[IkBothResult]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        arm = self.arm.value

        frame = self.frame.value

        model = self.model.value

        method = self.method.value

        mode = self.mode.value

        units = self.units.to_dict()

        results = []
        for results_item_data in self.results:
            results_item = results_item_data.to_dict()
            results.append(results_item)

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
                "results": results,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.ik_both_result import IkBothResult  # noqa: PLC0415
        from ..models.units import Units  # noqa: PLC0415

        d = dict(src_dict)
        arm = BothArmsName(d.pop("arm"))

        frame = FrameName(d.pop("frame"))

        model = ModelName(d.pop("model"))

        method = IkMethod(d.pop("method"))

        mode = IkModeName(d.pop("mode"))

        units = Units.from_dict(d.pop("units"))

        results = []
        _results = d.pop("results")
        for results_item_data in _results:
            results_item = IkBothResult.from_dict(results_item_data)

            results.append(results_item)

        ik_both_batch_response = cls(
            arm=arm,
            frame=frame,
            model=model,
            method=method,
            mode=mode,
            units=units,
            results=results,
        )

        ik_both_batch_response.additional_properties = d
        return ik_both_batch_response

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
