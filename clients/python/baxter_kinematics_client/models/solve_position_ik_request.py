from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.ros_joint_state import RosJointState
    from ..models.ros_pose_stamped import RosPoseStamped


T = TypeVar("T", bound="SolvePositionIkRequest")


@_attrs_define
class SolvePositionIkRequest:
    """The `SolvePositionIK` request.

    Example:
        {'pose_stamp': [{'header': {'frame_id': 'base', 'seq': 0, 'stamp': {'nsecs': 0, 'secs': 0}}, 'pose':
            {'orientation': {'w': 0.262162481772, 'x': -0.366894936773, 'y': 0.885980397775, 'z': 0.108155782462},
            'position': {'x': 0.657579481614, 'y': 0.851981417433, 'z': 0.0388352386502}}}], 'seed_angles': [], 'seed_mode':
            0}

    Attributes:
        pose_stamp (list[RosPoseStamped]): Endpoint poses to solve for (at least one; at most the server's batch cap).
        seed_angles (list[RosJointState] | Unset): Optional: none, or one seed per pose (every joint of the limb).
        seed_mode (int | Unset): 0 `SEED_AUTO` (default: the user seed if given, then the service's own), 1 `SEED_USER`
            (the user seed only), 2 `SEED_CURRENT` and 3 `SEED_NS_MAP` (act as `SEED_AUTO`: a
            stateless service has no current joint state and no null-space map).
    """

    pose_stamp: list[RosPoseStamped]
    seed_angles: list[RosJointState] | Unset = UNSET
    seed_mode: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        pose_stamp = []
        for pose_stamp_item_data in self.pose_stamp:
            pose_stamp_item = pose_stamp_item_data.to_dict()
            pose_stamp.append(pose_stamp_item)

        seed_angles: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.seed_angles, Unset):
            seed_angles = []
            for seed_angles_item_data in self.seed_angles:
                seed_angles_item = seed_angles_item_data.to_dict()
                seed_angles.append(seed_angles_item)

        seed_mode = self.seed_mode

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pose_stamp": pose_stamp,
            }
        )
        if seed_angles is not UNSET:
            field_dict["seed_angles"] = seed_angles
        if seed_mode is not UNSET:
            field_dict["seed_mode"] = seed_mode

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.ros_joint_state import RosJointState  # noqa: PLC0415
        from ..models.ros_pose_stamped import RosPoseStamped  # noqa: PLC0415

        d = dict(src_dict)
        pose_stamp = []
        _pose_stamp = d.pop("pose_stamp")
        for pose_stamp_item_data in _pose_stamp:
            pose_stamp_item = RosPoseStamped.from_dict(pose_stamp_item_data)

            pose_stamp.append(pose_stamp_item)

        _seed_angles = d.pop("seed_angles", UNSET)
        seed_angles: list[RosJointState] | Unset = UNSET
        if _seed_angles is not UNSET:
            seed_angles = []
            for seed_angles_item_data in _seed_angles:
                seed_angles_item = RosJointState.from_dict(seed_angles_item_data)

                seed_angles.append(seed_angles_item)

        seed_mode = d.pop("seed_mode", UNSET)

        solve_position_ik_request = cls(
            pose_stamp=pose_stamp,
            seed_angles=seed_angles,
            seed_mode=seed_mode,
        )

        return solve_position_ik_request
