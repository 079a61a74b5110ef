from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.case_solver_alpha_box_type_1 import CaseSolverAlphaBoxType1
from ..models.case_solver_alpha_box_type_2_type_1 import CaseSolverAlphaBoxType2Type1
from ..models.case_solver_alpha_box_type_3_type_1 import CaseSolverAlphaBoxType3Type1
from ..models.case_solver_direction_type_1 import CaseSolverDirectionType1
from ..models.case_solver_direction_type_2_type_1 import CaseSolverDirectionType2Type1
from ..models.case_solver_direction_type_3_type_1 import CaseSolverDirectionType3Type1
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="CaseSolver")



@_attrs_define
class CaseSolver:
    """ 
        Attributes:
            step_s (float | None | Unset): integration step (s); the grid has flight time / step_s points
            max_iterations (int | None | Unset):
            tolerance_x_m (float | None | Unset):
            tolerance_y_m (float | None | Unset):
            tolerance_vx_mps (float | None | Unset):
            gamma_tolerance (float | None | Unset):
            constraint_gain (float | None | Unset):
            direction (CaseSolverDirectionType1 | CaseSolverDirectionType2Type1 | CaseSolverDirectionType3Type1 | None |
                Unset):
            stall_cost_kg (float | None | Unset):
            stall_iterations (int | None | Unset):
            alpha_rate_weight (float | None | Unset): Weight w (kg s/rad^2) of the alpha-rate regulariser w * integral (d
                alpha/dt)^2 dt added to the optimiser's objective (not to the reported cost). Default 0.1 for both problems; 0
                switches it off.
            alpha_box (CaseSolverAlphaBoxType1 | CaseSolverAlphaBoxType2Type1 | CaseSolverAlphaBoxType3Type1 | None |
                Unset): How the optimiser keeps |alpha| <= alpha_max: `substitution` (default; the control is u with alpha =
                alpha_max sin(u / alpha_max)) or `active_set` (nodes on the bound held by a projected active set).
                docs/algorithm.md §10.
     """

    step_s: float | None | Unset = UNSET
    max_iterations: int | None | Unset = UNSET
    tolerance_x_m: float | None | Unset = UNSET
    tolerance_y_m: float | None | Unset = UNSET
    tolerance_vx_mps: float | None | Unset = UNSET
    gamma_tolerance: float | None | Unset = UNSET
    constraint_gain: float | None | Unset = UNSET
    direction: CaseSolverDirectionType1 | CaseSolverDirectionType2Type1 | CaseSolverDirectionType3Type1 | None | Unset = UNSET
    stall_cost_kg: float | None | Unset = UNSET
    stall_iterations: int | None | Unset = UNSET
    alpha_rate_weight: float | None | Unset = UNSET
    alpha_box: CaseSolverAlphaBoxType1 | CaseSolverAlphaBoxType2Type1 | CaseSolverAlphaBoxType3Type1 | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        step_s: float | None | Unset
        if isinstance(self.step_s, Unset):
            step_s = UNSET
        else:
            step_s = self.step_s

        max_iterations: int | None | Unset
        if isinstance(self.max_iterations, Unset):
            max_iterations = UNSET
        else:
            max_iterations = self.max_iterations

        tolerance_x_m: float | None | Unset
        if isinstance(self.tolerance_x_m, Unset):
            tolerance_x_m = UNSET
        else:
            tolerance_x_m = self.tolerance_x_m

        tolerance_y_m: float | None | Unset
        if isinstance(self.tolerance_y_m, Unset):
            tolerance_y_m = UNSET
        else:
            tolerance_y_m = self.tolerance_y_m

        tolerance_vx_mps: float | None | Unset
        if isinstance(self.tolerance_vx_mps, Unset):
            tolerance_vx_mps = UNSET
        else:
            tolerance_vx_mps = self.tolerance_vx_mps

        gamma_tolerance: float | None | Unset
        if isinstance(self.gamma_tolerance, Unset):
            gamma_tolerance = UNSET
        else:
            gamma_tolerance = self.gamma_tolerance

        constraint_gain: float | None | Unset
        if isinstance(self.constraint_gain, Unset):
            constraint_gain = UNSET
        else:
            constraint_gain = self.constraint_gain

        direction: None | str | Unset
        if isinstance(self.direction, Unset):
            direction = UNSET
        elif isinstance(self.direction, CaseSolverDirectionType1):
            direction = self.direction.value
        elif isinstance(self.direction, CaseSolverDirectionType2Type1):
            direction = self.direction.value
        elif isinstance(self.direction, CaseSolverDirectionType3Type1):
            direction = self.direction.value
        else:
            direction = self.direction

        stall_cost_kg: float | None | Unset
        if isinstance(self.stall_cost_kg, Unset):
            stall_cost_kg = UNSET
        else:
            stall_cost_kg = self.stall_cost_kg

        stall_iterations: int | None | Unset
        if isinstance(self.stall_iterations, Unset):
            stall_iterations = UNSET
        else:
            stall_iterations = self.stall_iterations

        alpha_rate_weight: float | None | Unset
        if isinstance(self.alpha_rate_weight, Unset):
            alpha_rate_weight = UNSET
        else:
            alpha_rate_weight = self.alpha_rate_weight

        alpha_box: None | str | Unset
        if isinstance(self.alpha_box, Unset):
            alpha_box = UNSET
        elif isinstance(self.alpha_box, CaseSolverAlphaBoxType1):
            alpha_box = self.alpha_box.value
        elif isinstance(self.alpha_box, CaseSolverAlphaBoxType2Type1):
            alpha_box = self.alpha_box.value
        elif isinstance(self.alpha_box, CaseSolverAlphaBoxType3Type1):
            alpha_box = self.alpha_box.value
        else:
            alpha_box = self.alpha_box


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if step_s is not UNSET:
            field_dict["step_s"] = step_s
        if max_iterations is not UNSET:
            field_dict["max_iterations"] = max_iterations
        if tolerance_x_m is not UNSET:
            field_dict["tolerance_x_m"] = tolerance_x_m
        if tolerance_y_m is not UNSET:
            field_dict["tolerance_y_m"] = tolerance_y_m
        if tolerance_vx_mps is not UNSET:
            field_dict["tolerance_vx_mps"] = tolerance_vx_mps
        if gamma_tolerance is not UNSET:
            field_dict["gamma_tolerance"] = gamma_tolerance
        if constraint_gain is not UNSET:
            field_dict["constraint_gain"] = constraint_gain
        if direction is not UNSET:
            field_dict["direction"] = direction
        if stall_cost_kg is not UNSET:
            field_dict["stall_cost_kg"] = stall_cost_kg
        if stall_iterations is not UNSET:
            field_dict["stall_iterations"] = stall_iterations
        if alpha_rate_weight is not UNSET:
            field_dict["alpha_rate_weight"] = alpha_rate_weight
        if alpha_box is not UNSET:
            field_dict["alpha_box"] = alpha_box

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_step_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        step_s = _parse_step_s(d.pop("step_s", UNSET))


        def _parse_max_iterations(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        max_iterations = _parse_max_iterations(d.pop("max_iterations", UNSET))


        def _parse_tolerance_x_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        tolerance_x_m = _parse_tolerance_x_m(d.pop("tolerance_x_m", UNSET))


        def _parse_tolerance_y_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        tolerance_y_m = _parse_tolerance_y_m(d.pop("tolerance_y_m", UNSET))


        def _parse_tolerance_vx_mps(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        tolerance_vx_mps = _parse_tolerance_vx_mps(d.pop("tolerance_vx_mps", UNSET))


        def _parse_gamma_tolerance(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        gamma_tolerance = _parse_gamma_tolerance(d.pop("gamma_tolerance", UNSET))


        def _parse_constraint_gain(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        constraint_gain = _parse_constraint_gain(d.pop("constraint_gain", UNSET))


        def _parse_direction(data: object) -> CaseSolverDirectionType1 | CaseSolverDirectionType2Type1 | CaseSolverDirectionType3Type1 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                direction_type_1 = CaseSolverDirectionType1(data)



                return direction_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, str):
                    raise TypeError()
                direction_type_2_type_1 = CaseSolverDirectionType2Type1(data)



                return direction_type_2_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, str):
                    raise TypeError()
                direction_type_3_type_1 = CaseSolverDirectionType3Type1(data)



                return direction_type_3_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CaseSolverDirectionType1 | CaseSolverDirectionType2Type1 | CaseSolverDirectionType3Type1 | None | Unset, data)

        direction = _parse_direction(d.pop("direction", UNSET))


        def _parse_stall_cost_kg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        stall_cost_kg = _parse_stall_cost_kg(d.pop("stall_cost_kg", UNSET))


        def _parse_stall_iterations(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        stall_iterations = _parse_stall_iterations(d.pop("stall_iterations", UNSET))


        def _parse_alpha_rate_weight(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        alpha_rate_weight = _parse_alpha_rate_weight(d.pop("alpha_rate_weight", UNSET))


        def _parse_alpha_box(data: object) -> CaseSolverAlphaBoxType1 | CaseSolverAlphaBoxType2Type1 | CaseSolverAlphaBoxType3Type1 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                alpha_box_type_1 = CaseSolverAlphaBoxType1(data)



                return alpha_box_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, str):
                    raise TypeError()
                alpha_box_type_2_type_1 = CaseSolverAlphaBoxType2Type1(data)



                return alpha_box_type_2_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, str):
                    raise TypeError()
                alpha_box_type_3_type_1 = CaseSolverAlphaBoxType3Type1(data)



                return alpha_box_type_3_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CaseSolverAlphaBoxType1 | CaseSolverAlphaBoxType2Type1 | CaseSolverAlphaBoxType3Type1 | None | Unset, data)

        alpha_box = _parse_alpha_box(d.pop("alpha_box", UNSET))


        case_solver = cls(
            step_s=step_s,
            max_iterations=max_iterations,
            tolerance_x_m=tolerance_x_m,
            tolerance_y_m=tolerance_y_m,
            tolerance_vx_mps=tolerance_vx_mps,
            gamma_tolerance=gamma_tolerance,
            constraint_gain=constraint_gain,
            direction=direction,
            stall_cost_kg=stall_cost_kg,
            stall_iterations=stall_iterations,
            alpha_rate_weight=alpha_rate_weight,
            alpha_box=alpha_box,
        )

        return case_solver

