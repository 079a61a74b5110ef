from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.case_constraints_q_formulation_type_1 import CaseConstraintsQFormulationType1
from ..models.case_constraints_q_formulation_type_2_type_1 import CaseConstraintsQFormulationType2Type1
from ..models.case_constraints_q_formulation_type_3_type_1 import CaseConstraintsQFormulationType3Type1
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="CaseConstraints")



@_attrs_define
class CaseConstraints:
    """ 
        Attributes:
            q_max_pa (float | None | Unset):
            q_weight (float | None | Unset):
            q_max_parachute_pa (float | None | Unset):
            q_weight_parachute (float | None | Unset):
            heat_rate_max_w_m2 (float | None | Unset): glide-phase bound on the Sutton–Graves stagnation-point heat rate
                (W/m^2)
            heat_rate_weight (float | None | Unset): its penalty weight (kg/((W/m^2)^2 s); default 4e6 / bound^2)
            heat_rate_max_parachute_w_m2 (float | None | Unset):
            heat_rate_weight_parachute (float | None | Unset):
            load_max_g (float | None | Unset): glide-phase bound on the sensed aerodynamic load (Earth g)
            load_weight (float | None | Unset): its penalty weight (kg/(g^2 s); default 4e6 / bound^2)
            load_max_parachute_g (float | None | Unset):
            load_weight_parachute (float | None | Unset):
            q_formulation (CaseConstraintsQFormulationType1 | CaseConstraintsQFormulationType2Type1 |
                CaseConstraintsQFormulationType3Type1 | None | Unset): How the path bounds (dynamic pressure, heat rate, load)
                are enforced. augmented_lagrangian (default) holds them to 0.1 % of the bound with one multiplier per grid
                interval; penalty is the thesis' KQ (Q - Qmax)^2 with q_weight / q_weight_parachute, and the same form for the
                others with their weights (results comparable with the thesis).
            alpha_max_deg (float | Unset):
     """

    q_max_pa: float | None | Unset = UNSET
    q_weight: float | None | Unset = UNSET
    q_max_parachute_pa: float | None | Unset = UNSET
    q_weight_parachute: float | None | Unset = UNSET
    heat_rate_max_w_m2: float | None | Unset = UNSET
    heat_rate_weight: float | None | Unset = UNSET
    heat_rate_max_parachute_w_m2: float | None | Unset = UNSET
    heat_rate_weight_parachute: float | None | Unset = UNSET
    load_max_g: float | None | Unset = UNSET
    load_weight: float | None | Unset = UNSET
    load_max_parachute_g: float | None | Unset = UNSET
    load_weight_parachute: float | None | Unset = UNSET
    q_formulation: CaseConstraintsQFormulationType1 | CaseConstraintsQFormulationType2Type1 | CaseConstraintsQFormulationType3Type1 | None | Unset = UNSET
    alpha_max_deg: float | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        q_max_pa: float | None | Unset
        if isinstance(self.q_max_pa, Unset):
            q_max_pa = UNSET
        else:
            q_max_pa = self.q_max_pa

        q_weight: float | None | Unset
        if isinstance(self.q_weight, Unset):
            q_weight = UNSET
        else:
            q_weight = self.q_weight

        q_max_parachute_pa: float | None | Unset
        if isinstance(self.q_max_parachute_pa, Unset):
            q_max_parachute_pa = UNSET
        else:
            q_max_parachute_pa = self.q_max_parachute_pa

        q_weight_parachute: float | None | Unset
        if isinstance(self.q_weight_parachute, Unset):
            q_weight_parachute = UNSET
        else:
            q_weight_parachute = self.q_weight_parachute

        heat_rate_max_w_m2: float | None | Unset
        if isinstance(self.heat_rate_max_w_m2, Unset):
            heat_rate_max_w_m2 = UNSET
        else:
            heat_rate_max_w_m2 = self.heat_rate_max_w_m2

        heat_rate_weight: float | None | Unset
        if isinstance(self.heat_rate_weight, Unset):
            heat_rate_weight = UNSET
        else:
            heat_rate_weight = self.heat_rate_weight

        heat_rate_max_parachute_w_m2: float | None | Unset
        if isinstance(self.heat_rate_max_parachute_w_m2, Unset):
            heat_rate_max_parachute_w_m2 = UNSET
        else:
            heat_rate_max_parachute_w_m2 = self.heat_rate_max_parachute_w_m2

        heat_rate_weight_parachute: float | None | Unset
        if isinstance(self.heat_rate_weight_parachute, Unset):
            heat_rate_weight_parachute = UNSET
        else:
            heat_rate_weight_parachute = self.heat_rate_weight_parachute

        load_max_g: float | None | Unset
        if isinstance(self.load_max_g, Unset):
            load_max_g = UNSET
        else:
            load_max_g = self.load_max_g

        load_weight: float | None | Unset
        if isinstance(self.load_weight, Unset):
            load_weight = UNSET
        else:
            load_weight = self.load_weight

        load_max_parachute_g: float | None | Unset
        if isinstance(self.load_max_parachute_g, Unset):
            load_max_parachute_g = UNSET
        else:
            load_max_parachute_g = self.load_max_parachute_g

        load_weight_parachute: float | None | Unset
        if isinstance(self.load_weight_parachute, Unset):
            load_weight_parachute = UNSET
        else:
            load_weight_parachute = self.load_weight_parachute

        q_formulation: None | str | Unset
        if isinstance(self.q_formulation, Unset):
            q_formulation = UNSET
        elif isinstance(self.q_formulation, CaseConstraintsQFormulationType1):
            q_formulation = self.q_formulation.value
        elif isinstance(self.q_formulation, CaseConstraintsQFormulationType2Type1):
            q_formulation = self.q_formulation.value
        elif isinstance(self.q_formulation, CaseConstraintsQFormulationType3Type1):
            q_formulation = self.q_formulation.value
        else:
            q_formulation = self.q_formulation

        alpha_max_deg = self.alpha_max_deg


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if q_max_pa is not UNSET:
            field_dict["q_max_pa"] = q_max_pa
        if q_weight is not UNSET:
            field_dict["q_weight"] = q_weight
        if q_max_parachute_pa is not UNSET:
            field_dict["q_max_parachute_pa"] = q_max_parachute_pa
        if q_weight_parachute is not UNSET:
            field_dict["q_weight_parachute"] = q_weight_parachute
        if heat_rate_max_w_m2 is not UNSET:
            field_dict["heat_rate_max_w_m2"] = heat_rate_max_w_m2
        if heat_rate_weight is not UNSET:
            field_dict["heat_rate_weight"] = heat_rate_weight
        if heat_rate_max_parachute_w_m2 is not UNSET:
            field_dict["heat_rate_max_parachute_w_m2"] = heat_rate_max_parachute_w_m2
        if heat_rate_weight_parachute is not UNSET:
            field_dict["heat_rate_weight_parachute"] = heat_rate_weight_parachute
        if load_max_g is not UNSET:
            field_dict["load_max_g"] = load_max_g
        if load_weight is not UNSET:
            field_dict["load_weight"] = load_weight
        if load_max_parachute_g is not UNSET:
            field_dict["load_max_parachute_g"] = load_max_parachute_g
        if load_weight_parachute is not UNSET:
            field_dict["load_weight_parachute"] = load_weight_parachute
        if q_formulation is not UNSET:
            field_dict["q_formulation"] = q_formulation
        if alpha_max_deg is not UNSET:
            field_dict["alpha_max_deg"] = alpha_max_deg

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_q_max_pa(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        q_max_pa = _parse_q_max_pa(d.pop("q_max_pa", UNSET))


        def _parse_q_weight(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        q_weight = _parse_q_weight(d.pop("q_weight", UNSET))


        def _parse_q_max_parachute_pa(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        q_max_parachute_pa = _parse_q_max_parachute_pa(d.pop("q_max_parachute_pa", UNSET))


        def _parse_q_weight_parachute(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        q_weight_parachute = _parse_q_weight_parachute(d.pop("q_weight_parachute", UNSET))


        def _parse_heat_rate_max_w_m2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        heat_rate_max_w_m2 = _parse_heat_rate_max_w_m2(d.pop("heat_rate_max_w_m2", UNSET))


        def _parse_heat_rate_weight(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        heat_rate_weight = _parse_heat_rate_weight(d.pop("heat_rate_weight", UNSET))


        def _parse_heat_rate_max_parachute_w_m2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        heat_rate_max_parachute_w_m2 = _parse_heat_rate_max_parachute_w_m2(d.pop("heat_rate_max_parachute_w_m2", UNSET))


        def _parse_heat_rate_weight_parachute(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        heat_rate_weight_parachute = _parse_heat_rate_weight_parachute(d.pop("heat_rate_weight_parachute", UNSET))


        def _parse_load_max_g(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        load_max_g = _parse_load_max_g(d.pop("load_max_g", UNSET))


        def _parse_load_weight(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        load_weight = _parse_load_weight(d.pop("load_weight", UNSET))


        def _parse_load_max_parachute_g(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        load_max_parachute_g = _parse_load_max_parachute_g(d.pop("load_max_parachute_g", UNSET))


        def _parse_load_weight_parachute(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        load_weight_parachute = _parse_load_weight_parachute(d.pop("load_weight_parachute", UNSET))


        def _parse_q_formulation(data: object) -> CaseConstraintsQFormulationType1 | CaseConstraintsQFormulationType2Type1 | CaseConstraintsQFormulationType3Type1 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                q_formulation_type_1 = CaseConstraintsQFormulationType1(data)



                return q_formulation_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, str):
                    raise TypeError()
                q_formulation_type_2_type_1 = CaseConstraintsQFormulationType2Type1(data)



                return q_formulation_type_2_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, str):
                    raise TypeError()
                q_formulation_type_3_type_1 = CaseConstraintsQFormulationType3Type1(data)



                return q_formulation_type_3_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CaseConstraintsQFormulationType1 | CaseConstraintsQFormulationType2Type1 | CaseConstraintsQFormulationType3Type1 | None | Unset, data)

        q_formulation = _parse_q_formulation(d.pop("q_formulation", UNSET))


        alpha_max_deg = d.pop("alpha_max_deg", UNSET)

        case_constraints = cls(
            q_max_pa=q_max_pa,
            q_weight=q_weight,
            q_max_parachute_pa=q_max_parachute_pa,
            q_weight_parachute=q_weight_parachute,
            heat_rate_max_w_m2=heat_rate_max_w_m2,
            heat_rate_weight=heat_rate_weight,
            heat_rate_max_parachute_w_m2=heat_rate_max_parachute_w_m2,
            heat_rate_weight_parachute=heat_rate_weight_parachute,
            load_max_g=load_max_g,
            load_weight=load_weight,
            load_max_parachute_g=load_max_parachute_g,
            load_weight_parachute=load_weight_parachute,
            q_formulation=q_formulation,
            alpha_max_deg=alpha_max_deg,
        )

        return case_constraints

