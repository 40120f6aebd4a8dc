from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.arm_name import ArmName
from ..models.loss_name import LossName
from ..models.measurement_frame import MeasurementFrame
from ..models.model_name import ModelName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.before_after import BeforeAfter
    from ..models.dh_out import DhOut
    from ..models.holdout_out import HoldoutOut
    from ..models.model_patch import ModelPatch
    from ..models.origin import Origin
    from ..models.parameter_out import ParameterOut
    from ..models.position import Position
    from ..models.residual_out import ResidualOut
    from ..models.suggestion_out import SuggestionOut
    from ..models.unidentifiable_out import UnidentifiableOut


T = TypeVar("T", bound="CalibrateResponse")


@_attrs_define
class CalibrateResponse:
    """The answer to a calibration.

    Attributes:
        arm (ArmName): Which arm a request is for (`both`: see [`ArmSelection`]); answers echo it.
        model (ModelName): The kinematic model.
        frame (MeasurementFrame): Where measured positions are given.
        loss (LossName): The loss on each measurement's residual length.
        fitted (int): Measurements fitted.
        parameters (list[ParameterOut]): Every parameter asked for.
        unidentifiable (list[UnidentifiableOut]): What the data cannot tell apart, and why.
        residual_rms (BeforeAfter): Before and after the fit \\[m\\].
        residual_max (BeforeAfter): Before and after the fit \\[m\\].
        residuals (list[ResidualOut]): Per measurement, in request order.
        outliers (list[int]): Indices of measurements flagged as outliers (residual beyond 4 robust standard
            deviations).
        sigma (float): The estimated standard deviation of one measured coordinate \\[m\\].
        singular_values (list[float]): Its singular values, largest first.
        iterations (int): Gauss–Newton iterations.
        converged (bool): Whether the fit converged before the iteration cap.
        point (Position): A position \\[m\\].
        dh (DhOut): The calibrated arm as a standard DH table: `x_base_hand = shoulder · A_1 ⋯ A_7 · hand`, with
            `A_i = Rz(q_i + θoff_i) · Tz(d_i) · Tx(a_i) · Rx(α_i)`.
        urdf (str): The robot's URDF with this arm's joint origins corrected (offsets folded into the
            joints' `rpy`): load it with `--urdf`.
        model_patch (ModelPatch): A calibrated arm as a request sends it back in `calibration` (`/fk`, `/ik`,
            `/jacobian`,
            `/velocity`, `/dynamics`, `/trajectory`): the arm's whole kinematic geometry, in m and rad
            whatever the request's `angle_unit`.
        loss_scale (float | None | Unset): Huber's kink \\[m\\] (`null` for the squared loss).
        holdout (HoldoutOut | None | Unset):
        condition_number (float | None | Unset): Condition number of the column-scaled identification Jacobian (`null`
            when some direction
            is not identified).
        tracker (None | Origin | Unset):
        suggestions (list[SuggestionOut] | None | Unset): With `suggest`: the poses to measure next.
    """

    arm: ArmName
    model: ModelName
    frame: MeasurementFrame
    loss: LossName
    fitted: int
    parameters: list[ParameterOut]
    unidentifiable: list[UnidentifiableOut]
    residual_rms: BeforeAfter
    residual_max: BeforeAfter
    residuals: list[ResidualOut]
    outliers: list[int]
    sigma: float
    singular_values: list[float]
    iterations: int
    converged: bool
    point: Position
    dh: DhOut
    urdf: str
    model_patch: ModelPatch
    loss_scale: float | None | Unset = UNSET
    holdout: HoldoutOut | None | Unset = UNSET
    condition_number: float | None | Unset = UNSET
    tracker: None | Origin | Unset = UNSET
    suggestions: list[SuggestionOut] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.holdout_out import HoldoutOut  # noqa: PLC0415
        from ..models.origin import Origin  # noqa: PLC0415

        arm = self.arm.value

        model = self.model.value

        frame = self.frame.value

        loss = self.loss.value

        fitted = self.fitted

        parameters = []
        for parameters_item_data in self.parameters:
            parameters_item = parameters_item_data.to_dict()
            parameters.append(parameters_item)

        unidentifiable = []
        for unidentifiable_item_data in self.unidentifiable:
            unidentifiable_item = unidentifiable_item_data.to_dict()
            unidentifiable.append(unidentifiable_item)

        residual_rms = self.residual_rms.to_dict()

        residual_max = self.residual_max.to_dict()

        residuals = []
        for residuals_item_data in self.residuals:
            residuals_item = residuals_item_data.to_dict()
            residuals.append(residuals_item)

        outliers = self.outliers

        sigma = self.sigma

        singular_values = self.singular_values

        iterations = self.iterations

        converged = self.converged

        point = self.point.to_dict()

        dh = self.dh.to_dict()

        urdf = self.urdf

        model_patch = self.model_patch.to_dict()

        loss_scale: float | None | Unset
        if isinstance(self.loss_scale, Unset):
            loss_scale = UNSET
        else:
            loss_scale = self.loss_scale

        holdout: dict[str, Any] | None | Unset
        if isinstance(self.holdout, Unset):
            holdout = UNSET
        elif isinstance(self.holdout, HoldoutOut):
            holdout = self.holdout.to_dict()
        else:
            holdout = self.holdout

        condition_number: float | None | Unset
        if isinstance(self.condition_number, Unset):
            condition_number = UNSET
        else:
            condition_number = self.condition_number

        tracker: dict[str, Any] | None | Unset
        if isinstance(self.tracker, Unset):
            tracker = UNSET
        elif isinstance(self.tracker, Origin):
            tracker = self.tracker.to_dict()
        else:
            tracker = self.tracker

        suggestions: list[dict[str, Any]] | None | Unset
        if isinstance(self.suggestions, Unset):
            suggestions = UNSET
        elif isinstance(self.suggestions, list):
            suggestions = []
            for suggestions_type_0_item_data in self.suggestions:
                suggestions_type_0_item = suggestions_type_0_item_data.to_dict()
                suggestions.append(suggestions_type_0_item)

        else:
            suggestions = self.suggestions

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "arm": arm,
                "model": model,
                "frame": frame,
                "loss": loss,
                "fitted": fitted,
                "parameters": parameters,
                "unidentifiable": unidentifiable,
                "residual_rms": residual_rms,
                "residual_max": residual_max,
                "residuals": residuals,
                "outliers": outliers,
                "sigma": sigma,
                "singular_values": singular_values,
                "iterations": iterations,
                "converged": converged,
                "point": point,
                "dh": dh,
                "urdf": urdf,
                "model_patch": model_patch,
            }
        )
        if loss_scale is not UNSET:
            field_dict["loss_scale"] = loss_scale
        if holdout is not UNSET:
            field_dict["holdout"] = holdout
        if condition_number is not UNSET:
            field_dict["condition_number"] = condition_number
        if tracker is not UNSET:
            field_dict["tracker"] = tracker
        if suggestions is not UNSET:
            field_dict["suggestions"] = suggestions

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.before_after import BeforeAfter  # noqa: PLC0415
        from ..models.dh_out import DhOut  # noqa: PLC0415
        from ..models.holdout_out import HoldoutOut  # noqa: PLC0415
        from ..models.model_patch import ModelPatch  # noqa: PLC0415
        from ..models.origin import Origin  # noqa: PLC0415
        from ..models.parameter_out import ParameterOut  # noqa: PLC0415
        from ..models.position import Position  # noqa: PLC0415
        from ..models.residual_out import ResidualOut  # noqa: PLC0415
        from ..models.suggestion_out import SuggestionOut  # noqa: PLC0415
        from ..models.unidentifiable_out import UnidentifiableOut  # noqa: PLC0415

        d = dict(src_dict)
        arm = ArmName(d.pop("arm"))

        model = ModelName(d.pop("model"))

        frame = MeasurementFrame(d.pop("frame"))

        loss = LossName(d.pop("loss"))

        fitted = d.pop("fitted")

        parameters = []
        _parameters = d.pop("parameters")
        for parameters_item_data in _parameters:
            parameters_item = ParameterOut.from_dict(parameters_item_data)

            parameters.append(parameters_item)

        unidentifiable = []
        _unidentifiable = d.pop("unidentifiable")
        for unidentifiable_item_data in _unidentifiable:
            unidentifiable_item = UnidentifiableOut.from_dict(unidentifiable_item_data)

            unidentifiable.append(unidentifiable_item)

        residual_rms = BeforeAfter.from_dict(d.pop("residual_rms"))

        residual_max = BeforeAfter.from_dict(d.pop("residual_max"))

        residuals = []
        _residuals = d.pop("residuals")
        for residuals_item_data in _residuals:
            residuals_item = ResidualOut.from_dict(residuals_item_data)

            residuals.append(residuals_item)

        outliers = cast(list[int], d.pop("outliers"))

        sigma = d.pop("sigma")

        singular_values = cast(list[float], d.pop("singular_values"))

        iterations = d.pop("iterations")

        converged = d.pop("converged")

        point = Position.from_dict(d.pop("point"))

        dh = DhOut.from_dict(d.pop("dh"))

        urdf = d.pop("urdf")

        model_patch = ModelPatch.from_dict(d.pop("model_patch"))

        def _parse_loss_scale(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        loss_scale = _parse_loss_scale(d.pop("loss_scale", UNSET))

        def _parse_holdout(data: object) -> HoldoutOut | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                holdout_type_0 = HoldoutOut.from_dict(data)

                return holdout_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(HoldoutOut | None | Unset, data)

        holdout = _parse_holdout(d.pop("holdout", UNSET))

        def _parse_condition_number(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        condition_number = _parse_condition_number(d.pop("condition_number", UNSET))

        def _parse_tracker(data: object) -> None | Origin | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                tracker_type_0 = Origin.from_dict(data)

                return tracker_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Origin | Unset, data)

        tracker = _parse_tracker(d.pop("tracker", UNSET))

        def _parse_suggestions(data: object) -> list[SuggestionOut] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                suggestions_type_0 = []
                _suggestions_type_0 = data
                for suggestions_type_0_item_data in _suggestions_type_0:
                    suggestions_type_0_item = SuggestionOut.from_dict(suggestions_type_0_item_data)

                    suggestions_type_0.append(suggestions_type_0_item)

                return suggestions_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[SuggestionOut] | None | Unset, data)

        suggestions = _parse_suggestions(d.pop("suggestions", UNSET))

        calibrate_response = cls(
            arm=arm,
            model=model,
            frame=frame,
            loss=loss,
            fitted=fitted,
            parameters=parameters,
            unidentifiable=unidentifiable,
            residual_rms=residual_rms,
            residual_max=residual_max,
            residuals=residuals,
            outliers=outliers,
            sigma=sigma,
            singular_values=singular_values,
            iterations=iterations,
            converged=converged,
            point=point,
            dh=dh,
            urdf=urdf,
            model_patch=model_patch,
            loss_scale=loss_scale,
            holdout=holdout,
            condition_number=condition_number,
            tracker=tracker,
            suggestions=suggestions,
        )

        calibrate_response.additional_properties = d
        return calibrate_response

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
