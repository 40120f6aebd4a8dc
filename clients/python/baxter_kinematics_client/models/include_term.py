from enum import StrEnum


class IncludeTerm(StrEnum):
    CORIOLIS_MATRIX = "coriolis_matrix"
    CORIOLIS_TORQUES = "coriolis_torques"
    GRAVITY_TORQUES = "gravity_torques"
    KINETIC_ENERGY = "kinetic_energy"
    MASS_MATRIX = "mass_matrix"
    POTENTIAL_ENERGY = "potential_energy"

    def __str__(self) -> str:
        return str(self.value)
