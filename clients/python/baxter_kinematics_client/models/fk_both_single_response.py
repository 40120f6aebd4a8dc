from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.both_arms_name import BothArmsName
from ..models.frame_name import FrameName
from ..models.model_name import ModelName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.fk_result import FkResult
    from ..models.units import Units


T = TypeVar("T", bound="FkBothSingleResponse")


@_attrs_define
class FkBothSingleResponse:
    """One problem

    Attributes:
        arm (BothArmsName): The `arm` a both-arm answer echoes: always `both` (its own type, so that the OpenAPI
            document
            tells a both-arm answer from a one-arm one).
        frame (FrameName): The frame poses are expressed in.
        model (ModelName): The kinematic model.
        units (Units): Units used in a response.
        left (FkResult | None | Unset):
        right (FkResult | None | Unset):
    """

    arm: BothArmsName
    frame: FrameName
    model: ModelName
    units: Units
    left: FkResult | None | Unset = UNSET
    right: FkResult | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.fk_result import FkResult  # noqa: PLC0415

        arm = self.arm.value

        frame = self.frame.value

        model = self.model.value

        units = self.units.to_dict()

        left: dict[str, Any] | None | Unset
        if isinstance(self.left, Unset):
            left = UNSET
        elif isinstance(self.left, FkResult):
            left = self.left.to_dict()
        else:
            left = self.left

        right: dict[str, Any] | None | Unset
        if isinstance(self.right, Unset):
            right = UNSET
        elif isinstance(self.right, FkResult):
            right = self.right.to_dict()
        else:
            right = self.right

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "arm": arm,
                "frame": frame,
                "model": model,
                "units": units,
            }
        )
        if left is not UNSET:
            field_dict["left"] = left
        if right is not UNSET:
            field_dict["right"] = right

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.fk_result import FkResult  # noqa: PLC0415
        from ..models.units import Units  # noqa: PLC0415

        d = dict(src_dict)
        arm = BothArmsName(d.pop("arm"))

        frame = FrameName(d.pop("frame"))

        model = ModelName(d.pop("model"))

        units = Units.from_dict(d.pop("units"))

        def _parse_left(data: object) -> FkResult | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                left_type_0 = FkResult.from_dict(data)

                return left_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(FkResult | None | Unset, data)

        left = _parse_left(d.pop("left", UNSET))

        def _parse_right(data: object) -> FkResult | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                right_type_0 = FkResult.from_dict(data)

                return right_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(FkResult | None | Unset, data)

        right = _parse_right(d.pop("right", UNSET))

        fk_both_single_response = cls(
            arm=arm,
            frame=frame,
            model=model,
            units=units,
            left=left,
            right=right,
        )

        fk_both_single_response.additional_properties = d
        return fk_both_single_response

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
