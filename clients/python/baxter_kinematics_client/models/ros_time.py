from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="RosTime")


@_attrs_define
class RosTime:
    """ROS 1 `time`.

    Attributes:
        secs (int | Unset): Seconds (ROS 2's `sec` is read too).
        nsecs (int | Unset): Nanoseconds (ROS 2's `nanosec` is read too).
    """

    secs: int | Unset = UNSET
    nsecs: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        secs = self.secs

        nsecs = self.nsecs

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if secs is not UNSET:
            field_dict["secs"] = secs
        if nsecs is not UNSET:
            field_dict["nsecs"] = nsecs

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        secs = d.pop("secs", UNSET)

        nsecs = d.pop("nsecs", UNSET)

        ros_time = cls(
            secs=secs,
            nsecs=nsecs,
        )

        return ros_time
