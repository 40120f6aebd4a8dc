from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.position import Position


T = TypeVar("T", bound="PayloadIn")


@_attrs_define
class PayloadIn:
    """A load rigidly held by the hand.

    Example:
        {'center_of_mass': {'x': 0.0, 'y': 0.0, 'z': 0.08}, 'mass': 1.0}

    Attributes:
        mass (float): Mass \\[kg\\], at least zero.
        center_of_mass (Position): A position \\[m\\].
        inertia (list[list[float]] | None | Unset): Rotational inertia about the centre of mass, hand-frame axes, row-
            major 3×3 \\[kg·m²\\]:
            symmetric, positive semi-definite, principal moments obeying the triangle inequality.
            Left out: a point mass.
    """

    mass: float
    center_of_mass: Position
    inertia: list[list[float]] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        mass = self.mass

        center_of_mass = self.center_of_mass.to_dict()

        inertia: list[list[float]] | None | Unset
        if isinstance(self.inertia, Unset):
            inertia = UNSET
        elif isinstance(self.inertia, list):
            inertia = []
            for inertia_type_0_item_data in self.inertia:
                inertia_type_0_item = inertia_type_0_item_data

                inertia.append(inertia_type_0_item)

        else:
            inertia = self.inertia

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "mass": mass,
                "center_of_mass": center_of_mass,
            }
        )
        if inertia is not UNSET:
            field_dict["inertia"] = inertia

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.position import Position  # noqa: PLC0415

        d = dict(src_dict)
        mass = d.pop("mass")

        center_of_mass = Position.from_dict(d.pop("center_of_mass"))

        def _parse_inertia(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                inertia_type_0 = []
                _inertia_type_0 = data
                for inertia_type_0_item_data in _inertia_type_0:
                    inertia_type_0_item = cast(list[float], inertia_type_0_item_data)

                    inertia_type_0.append(inertia_type_0_item)

                return inertia_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        inertia = _parse_inertia(d.pop("inertia", UNSET))

        payload_in = cls(
            mass=mass,
            center_of_mass=center_of_mass,
            inertia=inertia,
        )

        return payload_in
