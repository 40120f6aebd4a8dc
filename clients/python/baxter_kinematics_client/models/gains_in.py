from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.per_joint_schema_type_1_type_1 import PerJointSchemaType1Type1
    from ..models.per_joint_schema_type_1_type_2 import PerJointSchemaType1Type2


T = TypeVar("T", bound="GainsIn")


@_attrs_define
class GainsIn:
    """Gains of `pd` and `computed_torque`.

    Attributes:
        kp (float | list[float] | PerJointSchemaType1Type1 | PerJointSchemaType1Type2): One number for every joint, or a
            joint vector
        kd (float | list[float] | PerJointSchemaType1Type1 | PerJointSchemaType1Type2): One number for every joint, or a
            joint vector
    """

    kp: float | list[float] | PerJointSchemaType1Type1 | PerJointSchemaType1Type2
    kd: float | list[float] | PerJointSchemaType1Type1 | PerJointSchemaType1Type2

    def to_dict(self) -> dict[str, Any]:
        from ..models.per_joint_schema_type_1_type_1 import PerJointSchemaType1Type1  # noqa: PLC0415
        from ..models.per_joint_schema_type_1_type_2 import PerJointSchemaType1Type2  # noqa: PLC0415

        kp: dict[str, Any] | float | list[float]
        if isinstance(self.kp, list):
            kp = self.kp

        elif isinstance(self.kp, PerJointSchemaType1Type1):
            kp = self.kp.to_dict()
        elif isinstance(self.kp, PerJointSchemaType1Type2):
            kp = self.kp.to_dict()
        else:
            kp = self.kp

        kd: dict[str, Any] | float | list[float]
        if isinstance(self.kd, list):
            kd = self.kd

        elif isinstance(self.kd, PerJointSchemaType1Type1):
            kd = self.kd.to_dict()
        elif isinstance(self.kd, PerJointSchemaType1Type2):
            kd = self.kd.to_dict()
        else:
            kd = self.kd

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kp": kp,
                "kd": kd,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.per_joint_schema_type_1_type_1 import PerJointSchemaType1Type1  # noqa: PLC0415
        from ..models.per_joint_schema_type_1_type_2 import PerJointSchemaType1Type2  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_kp(data: object) -> float | list[float] | PerJointSchemaType1Type1 | PerJointSchemaType1Type2:
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_per_joint_schema_type_1_type_0 = cast(list[float], data)

                return componentsschemas_per_joint_schema_type_1_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_per_joint_schema_type_1_type_1 = PerJointSchemaType1Type1.from_dict(data)

                return componentsschemas_per_joint_schema_type_1_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_per_joint_schema_type_1_type_2 = PerJointSchemaType1Type2.from_dict(data)

                return componentsschemas_per_joint_schema_type_1_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | list[float] | PerJointSchemaType1Type1 | PerJointSchemaType1Type2, data)

        kp = _parse_kp(d.pop("kp"))

        def _parse_kd(data: object) -> float | list[float] | PerJointSchemaType1Type1 | PerJointSchemaType1Type2:
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_per_joint_schema_type_1_type_0 = cast(list[float], data)

                return componentsschemas_per_joint_schema_type_1_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_per_joint_schema_type_1_type_1 = PerJointSchemaType1Type1.from_dict(data)

                return componentsschemas_per_joint_schema_type_1_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_per_joint_schema_type_1_type_2 = PerJointSchemaType1Type2.from_dict(data)

                return componentsschemas_per_joint_schema_type_1_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | list[float] | PerJointSchemaType1Type1 | PerJointSchemaType1Type2, data)

        kd = _parse_kd(d.pop("kd"))

        gains_in = cls(
            kp=kp,
            kd=kd,
        )

        return gains_in
