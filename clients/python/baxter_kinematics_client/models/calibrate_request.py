from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.angle_unit import AngleUnit
from ..models.calibrate_request_arm import CalibrateRequestArm
from ..models.loss_name import LossName
from ..models.measurement_frame import MeasurementFrame
from ..models.model_name import ModelName
from ..models.output_format import OutputFormat
from ..models.parameter_group import ParameterGroup
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.measurement_in import MeasurementIn
    from ..models.position import Position


T = TypeVar("T", bound="CalibrateRequest")


@_attrs_define
class CalibrateRequest:
    """A calibration request.

    Attributes:
        measurements (list[MeasurementIn]): The measurements (at most 5000).
        arm (CalibrateRequestArm | Unset): This endpoint computes one arm: `left` (default) or `right`.
        model (ModelName | Unset): The kinematic model.
        angle_unit (AngleUnit | Unset): The unit of every angle in a request and its response.
        check_limits (bool | Unset): Reject joint readings outside the URDF limits (default true).
        frame (MeasurementFrame | Unset): Where measured positions are given.
        point (None | Position | Unset):
        parameters (list[ParameterGroup] | None | Unset): What to estimate: `joint_offsets` (default), `kinematic`, and
            `base` (the mount pose).
        loss (LossName | Unset): The loss on each measurement's residual length.
        loss_scale (float | None | Unset): Huber's kink on a residual's length \\[m\\] (default: three robust standard
            deviations of
            a least-squares fit's residuals).
        holdout (float | None | Unset): A share (0 to 0.5) of the measurements kept out of the fit to report its
            accuracy.
        suggest (int | None | Unset): Answer this many poses (1 to 50) to measure next.
        seed (int | None | Unset): Seed of the hold-out draw and of the candidate poses (default 1).
        max_iterations (int | None | Unset): Gauss–Newton iteration cap (1 to 200, default 50).
        format_ (None | OutputFormat | Unset):
    """

    measurements: list[MeasurementIn]
    arm: CalibrateRequestArm | Unset = UNSET
    model: ModelName | Unset = UNSET
    angle_unit: AngleUnit | Unset = UNSET
    check_limits: bool | Unset = UNSET
    frame: MeasurementFrame | Unset = UNSET
    point: None | Position | Unset = UNSET
    parameters: list[ParameterGroup] | None | Unset = UNSET
    loss: LossName | Unset = UNSET
    loss_scale: float | None | Unset = UNSET
    holdout: float | None | Unset = UNSET
    suggest: int | None | Unset = UNSET
    seed: int | None | Unset = UNSET
    max_iterations: int | None | Unset = UNSET
    format_: None | OutputFormat | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.position import Position  # noqa: PLC0415

        measurements = []
        for measurements_item_data in self.measurements:
            measurements_item = measurements_item_data.to_dict()
            measurements.append(measurements_item)

        arm: str | Unset = UNSET
        if not isinstance(self.arm, Unset):
            arm = self.arm.value

        model: str | Unset = UNSET
        if not isinstance(self.model, Unset):
            model = self.model.value

        angle_unit: str | Unset = UNSET
        if not isinstance(self.angle_unit, Unset):
            angle_unit = self.angle_unit.value

        check_limits = self.check_limits

        frame: str | Unset = UNSET
        if not isinstance(self.frame, Unset):
            frame = self.frame.value

        point: dict[str, Any] | None | Unset
        if isinstance(self.point, Unset):
            point = UNSET
        elif isinstance(self.point, Position):
            point = self.point.to_dict()
        else:
            point = self.point

        parameters: list[str] | None | Unset
        if isinstance(self.parameters, Unset):
            parameters = UNSET
        elif isinstance(self.parameters, list):
            parameters = []
            for parameters_type_0_item_data in self.parameters:
                parameters_type_0_item = parameters_type_0_item_data.value
                parameters.append(parameters_type_0_item)

        else:
            parameters = self.parameters

        loss: str | Unset = UNSET
        if not isinstance(self.loss, Unset):
            loss = self.loss.value

        loss_scale: float | None | Unset
        if isinstance(self.loss_scale, Unset):
            loss_scale = UNSET
        else:
            loss_scale = self.loss_scale

        holdout: float | None | Unset
        if isinstance(self.holdout, Unset):
            holdout = UNSET
        else:
            holdout = self.holdout

        suggest: int | None | Unset
        if isinstance(self.suggest, Unset):
            suggest = UNSET
        else:
            suggest = self.suggest

        seed: int | None | Unset
        if isinstance(self.seed, Unset):
            seed = UNSET
        else:
            seed = self.seed

        max_iterations: int | None | Unset
        if isinstance(self.max_iterations, Unset):
            max_iterations = UNSET
        else:
            max_iterations = self.max_iterations

        format_: None | str | Unset
        if isinstance(self.format_, Unset):
            format_ = UNSET
        elif isinstance(self.format_, OutputFormat):
            format_ = self.format_.value
        else:
            format_ = self.format_

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "measurements": measurements,
            }
        )
        if arm is not UNSET:
            field_dict["arm"] = arm
        if model is not UNSET:
            field_dict["model"] = model
        if angle_unit is not UNSET:
            field_dict["angle_unit"] = angle_unit
        if check_limits is not UNSET:
            field_dict["check_limits"] = check_limits
        if frame is not UNSET:
            field_dict["frame"] = frame
        if point is not UNSET:
            field_dict["point"] = point
        if parameters is not UNSET:
            field_dict["parameters"] = parameters
        if loss is not UNSET:
            field_dict["loss"] = loss
        if loss_scale is not UNSET:
            field_dict["loss_scale"] = loss_scale
        if holdout is not UNSET:
            field_dict["holdout"] = holdout
        if suggest is not UNSET:
            field_dict["suggest"] = suggest
        if seed is not UNSET:
            field_dict["seed"] = seed
        if max_iterations is not UNSET:
            field_dict["max_iterations"] = max_iterations
        if format_ is not UNSET:
            field_dict["format"] = format_

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.measurement_in import MeasurementIn  # noqa: PLC0415
        from ..models.position import Position  # noqa: PLC0415

        d = dict(src_dict)
        measurements = []
        _measurements = d.pop("measurements")
        for measurements_item_data in _measurements:
            measurements_item = MeasurementIn.from_dict(measurements_item_data)

            measurements.append(measurements_item)

        _arm = d.pop("arm", UNSET)
        arm: CalibrateRequestArm | Unset
        if isinstance(_arm, Unset):
            arm = UNSET
        else:
            arm = CalibrateRequestArm(_arm)

        _model = d.pop("model", UNSET)
        model: ModelName | Unset
        if isinstance(_model, Unset):
            model = UNSET
        else:
            model = ModelName(_model)

        _angle_unit = d.pop("angle_unit", UNSET)
        angle_unit: AngleUnit | Unset
        if isinstance(_angle_unit, Unset):
            angle_unit = UNSET
        else:
            angle_unit = AngleUnit(_angle_unit)

        check_limits = d.pop("check_limits", UNSET)

        _frame = d.pop("frame", UNSET)
        frame: MeasurementFrame | Unset
        if isinstance(_frame, Unset):
            frame = UNSET
        else:
            frame = MeasurementFrame(_frame)

        def _parse_point(data: object) -> None | Position | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                point_type_0 = Position.from_dict(data)

                return point_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Position | Unset, data)

        point = _parse_point(d.pop("point", UNSET))

        def _parse_parameters(data: object) -> list[ParameterGroup] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                parameters_type_0 = []
                _parameters_type_0 = data
                for parameters_type_0_item_data in _parameters_type_0:
                    parameters_type_0_item = ParameterGroup(parameters_type_0_item_data)

                    parameters_type_0.append(parameters_type_0_item)

                return parameters_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[ParameterGroup] | None | Unset, data)

        parameters = _parse_parameters(d.pop("parameters", UNSET))

        _loss = d.pop("loss", UNSET)
        loss: LossName | Unset
        if isinstance(_loss, Unset):
            loss = UNSET
        else:
            loss = LossName(_loss)

        def _parse_loss_scale(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        loss_scale = _parse_loss_scale(d.pop("loss_scale", UNSET))

        def _parse_holdout(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        holdout = _parse_holdout(d.pop("holdout", UNSET))

        def _parse_suggest(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        suggest = _parse_suggest(d.pop("suggest", UNSET))

        def _parse_seed(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        seed = _parse_seed(d.pop("seed", UNSET))

        def _parse_max_iterations(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        max_iterations = _parse_max_iterations(d.pop("max_iterations", UNSET))

        def _parse_format_(data: object) -> None | OutputFormat | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                format_type_0 = OutputFormat(data)

                return format_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | OutputFormat | Unset, data)

        format_ = _parse_format_(d.pop("format", UNSET))

        calibrate_request = cls(
            measurements=measurements,
            arm=arm,
            model=model,
            angle_unit=angle_unit,
            check_limits=check_limits,
            frame=frame,
            point=point,
            parameters=parameters,
            loss=loss,
            loss_scale=loss_scale,
            holdout=holdout,
            suggest=suggest,
            seed=seed,
            max_iterations=max_iterations,
            format_=format_,
        )

        calibrate_request.additional_properties = d
        return calibrate_request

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
