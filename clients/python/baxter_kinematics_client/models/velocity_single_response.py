from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.arm_name import ArmName
from ..models.direction import Direction
from ..models.expressed_in_name import ExpressedInName
from ..models.frame_name import FrameName
from ..models.method_name import MethodName
from ..models.model_name import ModelName
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.joints_out import JointsOut
    from ..models.residual_norm import ResidualNorm
    from ..models.twist_dto import TwistDto
    from ..models.units import Units


T = TypeVar("T", bound="VelocitySingleResponse")


@_attrs_define
class VelocitySingleResponse:
    """One problem

    Attributes:
        arm (ArmName): Which arm a request is for (`both`: see [`ArmSelection`]); answers echo it.
        frame (FrameName): The frame poses are expressed in.
        expressed_in (ExpressedInName): The axes a Jacobian or twist is expressed in; the reference point is always the
            end-effector.
        model (ModelName): The kinematic model.
        units (Units): Units used in a response.
        direction (Direction): Forward or inverse.
        velocity_limit_ratio (JointsOut): A joint vector in a response: keyed by short name, in chain order.
        exceeds_velocity_limits (bool): Whether any joint is over its URDF velocity limit.
        joints_over_velocity_limit (list[str]): The joints over their limit (short names).
        twist (None | TwistDto | Unset):
        joint_velocities (JointsOut | None | Unset):
        achieved_twist (None | TwistDto | Unset):
        residual (None | TwistDto | Unset):
        residual_norm (None | ResidualNorm | Unset):
        method (MethodName | None | Unset):
        damping (float | None | Unset): Inverse: the damping λ used (m/rad; 0 away from singularities and for
            `pseudoinverse`).
        null_space_velocities (JointsOut | None | Unset):
        scale (float | None | Unset): Inverse: the factor the joint velocities were scaled by to fit the limits (1 if
            not).
        sigma_min (float | None | Unset): Inverse: the smallest singular value of the Jacobian (m/rad).
        rank (int | None | Unset): Inverse: the numerical rank of the Jacobian.
        near_singular (bool | None | Unset): Inverse: whether the smallest singular value is below the damping
            threshold.
    """

    arm: ArmName
    frame: FrameName
    expressed_in: ExpressedInName
    model: ModelName
    units: Units
    direction: Direction
    velocity_limit_ratio: JointsOut
    exceeds_velocity_limits: bool
    joints_over_velocity_limit: list[str]
    twist: None | TwistDto | Unset = UNSET
    joint_velocities: JointsOut | None | Unset = UNSET
    achieved_twist: None | TwistDto | Unset = UNSET
    residual: None | TwistDto | Unset = UNSET
    residual_norm: None | ResidualNorm | Unset = UNSET
    method: MethodName | None | Unset = UNSET
    damping: float | None | Unset = UNSET
    null_space_velocities: JointsOut | None | Unset = UNSET
    scale: float | None | Unset = UNSET
    sigma_min: float | None | Unset = UNSET
    rank: int | None | Unset = UNSET
    near_singular: bool | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.joints_out import JointsOut  # noqa: PLC0415
        from ..models.residual_norm import ResidualNorm  # noqa: PLC0415
        from ..models.twist_dto import TwistDto  # noqa: PLC0415

        arm = self.arm.value

        frame = self.frame.value

        expressed_in = self.expressed_in.value

        model = self.model.value

        units = self.units.to_dict()

        direction = self.direction.value

        velocity_limit_ratio = self.velocity_limit_ratio.to_dict()

        exceeds_velocity_limits = self.exceeds_velocity_limits

        joints_over_velocity_limit = self.joints_over_velocity_limit

        twist: dict[str, Any] | None | Unset
        if isinstance(self.twist, Unset):
            twist = UNSET
        elif isinstance(self.twist, TwistDto):
            twist = self.twist.to_dict()
        else:
            twist = self.twist

        joint_velocities: dict[str, Any] | None | Unset
        if isinstance(self.joint_velocities, Unset):
            joint_velocities = UNSET
        elif isinstance(self.joint_velocities, JointsOut):
            joint_velocities = self.joint_velocities.to_dict()
        else:
            joint_velocities = self.joint_velocities

        achieved_twist: dict[str, Any] | None | Unset
        if isinstance(self.achieved_twist, Unset):
            achieved_twist = UNSET
        elif isinstance(self.achieved_twist, TwistDto):
            achieved_twist = self.achieved_twist.to_dict()
        else:
            achieved_twist = self.achieved_twist

        residual: dict[str, Any] | None | Unset
        if isinstance(self.residual, Unset):
            residual = UNSET
        elif isinstance(self.residual, TwistDto):
            residual = self.residual.to_dict()
        else:
            residual = self.residual

        residual_norm: dict[str, Any] | None | Unset
        if isinstance(self.residual_norm, Unset):
            residual_norm = UNSET
        elif isinstance(self.residual_norm, ResidualNorm):
            residual_norm = self.residual_norm.to_dict()
        else:
            residual_norm = self.residual_norm

        method: None | str | Unset
        if isinstance(self.method, Unset):
            method = UNSET
        elif isinstance(self.method, MethodName):
            method = self.method.value
        else:
            method = self.method

        damping: float | None | Unset
        if isinstance(self.damping, Unset):
            damping = UNSET
        else:
            damping = self.damping

        null_space_velocities: dict[str, Any] | None | Unset
        if isinstance(self.null_space_velocities, Unset):
            null_space_velocities = UNSET
        elif isinstance(self.null_space_velocities, JointsOut):
            null_space_velocities = self.null_space_velocities.to_dict()
        else:
            null_space_velocities = self.null_space_velocities

        scale: float | None | Unset
        if isinstance(self.scale, Unset):
            scale = UNSET
        else:
            scale = self.scale

        sigma_min: float | None | Unset
        if isinstance(self.sigma_min, Unset):
            sigma_min = UNSET
        else:
            sigma_min = self.sigma_min

        rank: int | None | Unset
        if isinstance(self.rank, Unset):
            rank = UNSET
        else:
            rank = self.rank

        near_singular: bool | None | Unset
        if isinstance(self.near_singular, Unset):
            near_singular = UNSET
        else:
            near_singular = self.near_singular

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "arm": arm,
                "frame": frame,
                "expressed_in": expressed_in,
                "model": model,
                "units": units,
                "direction": direction,
                "velocity_limit_ratio": velocity_limit_ratio,
                "exceeds_velocity_limits": exceeds_velocity_limits,
                "joints_over_velocity_limit": joints_over_velocity_limit,
            }
        )
        if twist is not UNSET:
            field_dict["twist"] = twist
        if joint_velocities is not UNSET:
            field_dict["joint_velocities"] = joint_velocities
        if achieved_twist is not UNSET:
            field_dict["achieved_twist"] = achieved_twist
        if residual is not UNSET:
            field_dict["residual"] = residual
        if residual_norm is not UNSET:
            field_dict["residual_norm"] = residual_norm
        if method is not UNSET:
            field_dict["method"] = method
        if damping is not UNSET:
            field_dict["damping"] = damping
        if null_space_velocities is not UNSET:
            field_dict["null_space_velocities"] = null_space_velocities
        if scale is not UNSET:
            field_dict["scale"] = scale
        if sigma_min is not UNSET:
            field_dict["sigma_min"] = sigma_min
        if rank is not UNSET:
            field_dict["rank"] = rank
        if near_singular is not UNSET:
            field_dict["near_singular"] = near_singular

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joints_out import JointsOut  # noqa: PLC0415
        from ..models.residual_norm import ResidualNorm  # noqa: PLC0415
        from ..models.twist_dto import TwistDto  # noqa: PLC0415
        from ..models.units import Units  # noqa: PLC0415

        d = dict(src_dict)
        arm = ArmName(d.pop("arm"))

        frame = FrameName(d.pop("frame"))

        expressed_in = ExpressedInName(d.pop("expressed_in"))

        model = ModelName(d.pop("model"))

        units = Units.from_dict(d.pop("units"))

        direction = Direction(d.pop("direction"))

        velocity_limit_ratio = JointsOut.from_dict(d.pop("velocity_limit_ratio"))

        exceeds_velocity_limits = d.pop("exceeds_velocity_limits")

        joints_over_velocity_limit = cast(list[str], d.pop("joints_over_velocity_limit"))

        def _parse_twist(data: object) -> None | TwistDto | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                twist_type_0 = TwistDto.from_dict(data)

                return twist_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TwistDto | Unset, data)

        twist = _parse_twist(d.pop("twist", UNSET))

        def _parse_joint_velocities(data: object) -> JointsOut | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                joint_velocities_type_0 = JointsOut.from_dict(data)

                return joint_velocities_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JointsOut | None | Unset, data)

        joint_velocities = _parse_joint_velocities(d.pop("joint_velocities", UNSET))

        def _parse_achieved_twist(data: object) -> None | TwistDto | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                achieved_twist_type_0 = TwistDto.from_dict(data)

                return achieved_twist_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TwistDto | Unset, data)

        achieved_twist = _parse_achieved_twist(d.pop("achieved_twist", UNSET))

        def _parse_residual(data: object) -> None | TwistDto | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                residual_type_0 = TwistDto.from_dict(data)

                return residual_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TwistDto | Unset, data)

        residual = _parse_residual(d.pop("residual", UNSET))

        def _parse_residual_norm(data: object) -> None | ResidualNorm | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                residual_norm_type_0 = ResidualNorm.from_dict(data)

                return residual_norm_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ResidualNorm | Unset, data)

        residual_norm = _parse_residual_norm(d.pop("residual_norm", UNSET))

        def _parse_method(data: object) -> MethodName | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                method_type_0 = MethodName(data)

                return method_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(MethodName | None | Unset, data)

        method = _parse_method(d.pop("method", UNSET))

        def _parse_damping(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        damping = _parse_damping(d.pop("damping", UNSET))

        def _parse_null_space_velocities(data: object) -> JointsOut | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                null_space_velocities_type_0 = JointsOut.from_dict(data)

                return null_space_velocities_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JointsOut | None | Unset, data)

        null_space_velocities = _parse_null_space_velocities(d.pop("null_space_velocities", UNSET))

        def _parse_scale(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        scale = _parse_scale(d.pop("scale", UNSET))

        def _parse_sigma_min(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sigma_min = _parse_sigma_min(d.pop("sigma_min", UNSET))

        def _parse_rank(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        rank = _parse_rank(d.pop("rank", UNSET))

        def _parse_near_singular(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        near_singular = _parse_near_singular(d.pop("near_singular", UNSET))

        velocity_single_response = cls(
            arm=arm,
            frame=frame,
            expressed_in=expressed_in,
            model=model,
            units=units,
            direction=direction,
            velocity_limit_ratio=velocity_limit_ratio,
            exceeds_velocity_limits=exceeds_velocity_limits,
            joints_over_velocity_limit=joints_over_velocity_limit,
            twist=twist,
            joint_velocities=joint_velocities,
            achieved_twist=achieved_twist,
            residual=residual,
            residual_norm=residual_norm,
            method=method,
            damping=damping,
            null_space_velocities=null_space_velocities,
            scale=scale,
            sigma_min=sigma_min,
            rank=rank,
            near_singular=near_singular,
        )

        velocity_single_response.additional_properties = d
        return velocity_single_response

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
