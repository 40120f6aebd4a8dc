from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.ros_time import RosTime


T = TypeVar("T", bound="RosHeader")


@_attrs_define
class RosHeader:
    """`std_msgs/Header`.

    Attributes:
        seq (int | Unset): Sequence number (not used).
        stamp (RosTime | Unset): ROS 1 `time`.
        frame_id (str | Unset): The frame: `base` (`/base` and an empty id are read as `base`). Example: base.
    """

    seq: int | Unset = UNSET
    stamp: RosTime | Unset = UNSET
    frame_id: str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        seq = self.seq

        stamp: dict[str, Any] | Unset = UNSET
        if not isinstance(self.stamp, Unset):
            stamp = self.stamp.to_dict()

        frame_id = self.frame_id

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if seq is not UNSET:
            field_dict["seq"] = seq
        if stamp is not UNSET:
            field_dict["stamp"] = stamp
        if frame_id is not UNSET:
            field_dict["frame_id"] = frame_id

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.ros_time import RosTime  # noqa: PLC0415

        d = dict(src_dict)
        seq = d.pop("seq", UNSET)

        _stamp = d.pop("stamp", UNSET)
        stamp: RosTime | Unset
        if isinstance(_stamp, Unset):
            stamp = UNSET
        else:
            stamp = RosTime.from_dict(_stamp)

        frame_id = d.pop("frame_id", UNSET)

        ros_header = cls(
            seq=seq,
            stamp=stamp,
            frame_id=frame_id,
        )

        return ros_header
