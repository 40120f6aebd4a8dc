from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.arms import Arms
    from ..models.collision_info import CollisionInfo
    from ..models.dh_tables import DhTables
    from ..models.robot_units import RobotUnits


T = TypeVar("T", bound="RobotResponse")


@_attrs_define
class RobotResponse:
    """The robot model the service computes with.

    Attributes:
        name (str): The URDF's robot name.
        source (str): `embedded` or the file name given with `--urdf`.
        joint_names (list[str]): Joint names in chain order.
        base_frame (str): The base frame of poses with `frame: "base"`.
        units (RobotUnits): The units of `/robot`.
        arms (Arms): Both arms.
        dh (DhTables): The DH tables (frame 0 = the shoulder frame, frame 7 = the hand).
        collision (CollisionInfo): The collision model of the whole robot.
    """

    name: str
    source: str
    joint_names: list[str]
    base_frame: str
    units: RobotUnits
    arms: Arms
    dh: DhTables
    collision: CollisionInfo
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        source = self.source

        joint_names = self.joint_names

        base_frame = self.base_frame

        units = self.units.to_dict()

        arms = self.arms.to_dict()

        dh = self.dh.to_dict()

        collision = self.collision.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "name": name,
                "source": source,
                "joint_names": joint_names,
                "base_frame": base_frame,
                "units": units,
                "arms": arms,
                "dh": dh,
                "collision": collision,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.arms import Arms  # noqa: PLC0415
        from ..models.collision_info import CollisionInfo  # noqa: PLC0415
        from ..models.dh_tables import DhTables  # noqa: PLC0415
        from ..models.robot_units import RobotUnits  # noqa: PLC0415

        d = dict(src_dict)
        name = d.pop("name")

        source = d.pop("source")

        joint_names = cast(list[str], d.pop("joint_names"))

        base_frame = d.pop("base_frame")

        units = RobotUnits.from_dict(d.pop("units"))

        arms = Arms.from_dict(d.pop("arms"))

        dh = DhTables.from_dict(d.pop("dh"))

        collision = CollisionInfo.from_dict(d.pop("collision"))

        robot_response = cls(
            name=name,
            source=source,
            joint_names=joint_names,
            base_frame=base_frame,
            units=units,
            arms=arms,
            dh=dh,
            collision=collision,
        )

        robot_response.additional_properties = d
        return robot_response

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
