from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.trajectory_phase_item import TrajectoryPhaseItem
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Trajectory")



@_attrs_define
class Trajectory:
    """ Every integration grid point from landing (t = 0) back to entry.

        Attributes:
            t_s (list[float | None]):
            x_m (list[float | None]):
            y_m (list[float | None]):
            vx_mps (list[float | None]):
            vy_mps (list[float | None]):
            theta_deg (list[float | None]):
            alpha_deg (list[float | None]):
            gamma_deg (list[float | None]):
            q_pa (list[float | None]):
            mach (list[float | None]):
            wind_mps (list[float | None]):
            phase (list[TrajectoryPhaseItem]):
            heat_rate_w_m2 (list[float | None] | Unset):
            load_g (list[float | None] | Unset):
            mass_kg (list[float | None] | Unset):
            throttle (list[float | None] | Unset):
            thrust_direction_deg (list[float | None] | Unset):
     """

    t_s: list[float | None]
    x_m: list[float | None]
    y_m: list[float | None]
    vx_mps: list[float | None]
    vy_mps: list[float | None]
    theta_deg: list[float | None]
    alpha_deg: list[float | None]
    gamma_deg: list[float | None]
    q_pa: list[float | None]
    mach: list[float | None]
    wind_mps: list[float | None]
    phase: list[TrajectoryPhaseItem]
    heat_rate_w_m2: list[float | None] | Unset = UNSET
    load_g: list[float | None] | Unset = UNSET
    mass_kg: list[float | None] | Unset = UNSET
    throttle: list[float | None] | Unset = UNSET
    thrust_direction_deg: list[float | None] | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        t_s = []
        for componentsschemas_series_item_data in self.t_s:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            t_s.append(componentsschemas_series_item)



        x_m = []
        for componentsschemas_series_item_data in self.x_m:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            x_m.append(componentsschemas_series_item)



        y_m = []
        for componentsschemas_series_item_data in self.y_m:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            y_m.append(componentsschemas_series_item)



        vx_mps = []
        for componentsschemas_series_item_data in self.vx_mps:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            vx_mps.append(componentsschemas_series_item)



        vy_mps = []
        for componentsschemas_series_item_data in self.vy_mps:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            vy_mps.append(componentsschemas_series_item)



        theta_deg = []
        for componentsschemas_series_item_data in self.theta_deg:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            theta_deg.append(componentsschemas_series_item)



        alpha_deg = []
        for componentsschemas_series_item_data in self.alpha_deg:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            alpha_deg.append(componentsschemas_series_item)



        gamma_deg = []
        for componentsschemas_series_item_data in self.gamma_deg:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            gamma_deg.append(componentsschemas_series_item)



        q_pa = []
        for componentsschemas_series_item_data in self.q_pa:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            q_pa.append(componentsschemas_series_item)



        mach = []
        for componentsschemas_series_item_data in self.mach:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            mach.append(componentsschemas_series_item)



        wind_mps = []
        for componentsschemas_series_item_data in self.wind_mps:
            componentsschemas_series_item: float | None
            componentsschemas_series_item = componentsschemas_series_item_data
            wind_mps.append(componentsschemas_series_item)



        phase = []
        for phase_item_data in self.phase:
            phase_item = phase_item_data.value
            phase.append(phase_item)



        heat_rate_w_m2: list[float | None] | Unset = UNSET
        if not isinstance(self.heat_rate_w_m2, Unset):
            heat_rate_w_m2 = []
            for componentsschemas_series_item_data in self.heat_rate_w_m2:
                componentsschemas_series_item: float | None
                componentsschemas_series_item = componentsschemas_series_item_data
                heat_rate_w_m2.append(componentsschemas_series_item)



        load_g: list[float | None] | Unset = UNSET
        if not isinstance(self.load_g, Unset):
            load_g = []
            for componentsschemas_series_item_data in self.load_g:
                componentsschemas_series_item: float | None
                componentsschemas_series_item = componentsschemas_series_item_data
                load_g.append(componentsschemas_series_item)



        mass_kg: list[float | None] | Unset = UNSET
        if not isinstance(self.mass_kg, Unset):
            mass_kg = []
            for componentsschemas_series_item_data in self.mass_kg:
                componentsschemas_series_item: float | None
                componentsschemas_series_item = componentsschemas_series_item_data
                mass_kg.append(componentsschemas_series_item)



        throttle: list[float | None] | Unset = UNSET
        if not isinstance(self.throttle, Unset):
            throttle = []
            for componentsschemas_series_item_data in self.throttle:
                componentsschemas_series_item: float | None
                componentsschemas_series_item = componentsschemas_series_item_data
                throttle.append(componentsschemas_series_item)



        thrust_direction_deg: list[float | None] | Unset = UNSET
        if not isinstance(self.thrust_direction_deg, Unset):
            thrust_direction_deg = []
            for componentsschemas_series_item_data in self.thrust_direction_deg:
                componentsschemas_series_item: float | None
                componentsschemas_series_item = componentsschemas_series_item_data
                thrust_direction_deg.append(componentsschemas_series_item)




        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "t_s": t_s,
            "x_m": x_m,
            "y_m": y_m,
            "vx_mps": vx_mps,
            "vy_mps": vy_mps,
            "theta_deg": theta_deg,
            "alpha_deg": alpha_deg,
            "gamma_deg": gamma_deg,
            "q_pa": q_pa,
            "mach": mach,
            "wind_mps": wind_mps,
            "phase": phase,
        })
        if heat_rate_w_m2 is not UNSET:
            field_dict["heat_rate_w_m2"] = heat_rate_w_m2
        if load_g is not UNSET:
            field_dict["load_g"] = load_g
        if mass_kg is not UNSET:
            field_dict["mass_kg"] = mass_kg
        if throttle is not UNSET:
            field_dict["throttle"] = throttle
        if thrust_direction_deg is not UNSET:
            field_dict["thrust_direction_deg"] = thrust_direction_deg

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        t_s = []
        _t_s = d.pop("t_s")
        for componentsschemas_series_item_data in (_t_s):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            t_s.append(componentsschemas_series_item)


        x_m = []
        _x_m = d.pop("x_m")
        for componentsschemas_series_item_data in (_x_m):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            x_m.append(componentsschemas_series_item)


        y_m = []
        _y_m = d.pop("y_m")
        for componentsschemas_series_item_data in (_y_m):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            y_m.append(componentsschemas_series_item)


        vx_mps = []
        _vx_mps = d.pop("vx_mps")
        for componentsschemas_series_item_data in (_vx_mps):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            vx_mps.append(componentsschemas_series_item)


        vy_mps = []
        _vy_mps = d.pop("vy_mps")
        for componentsschemas_series_item_data in (_vy_mps):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            vy_mps.append(componentsschemas_series_item)


        theta_deg = []
        _theta_deg = d.pop("theta_deg")
        for componentsschemas_series_item_data in (_theta_deg):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            theta_deg.append(componentsschemas_series_item)


        alpha_deg = []
        _alpha_deg = d.pop("alpha_deg")
        for componentsschemas_series_item_data in (_alpha_deg):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            alpha_deg.append(componentsschemas_series_item)


        gamma_deg = []
        _gamma_deg = d.pop("gamma_deg")
        for componentsschemas_series_item_data in (_gamma_deg):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            gamma_deg.append(componentsschemas_series_item)


        q_pa = []
        _q_pa = d.pop("q_pa")
        for componentsschemas_series_item_data in (_q_pa):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            q_pa.append(componentsschemas_series_item)


        mach = []
        _mach = d.pop("mach")
        for componentsschemas_series_item_data in (_mach):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            mach.append(componentsschemas_series_item)


        wind_mps = []
        _wind_mps = d.pop("wind_mps")
        for componentsschemas_series_item_data in (_wind_mps):
            def _parse_componentsschemas_series_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

            wind_mps.append(componentsschemas_series_item)


        phase = []
        _phase = d.pop("phase")
        for phase_item_data in (_phase):
            phase_item = TrajectoryPhaseItem(phase_item_data)



            phase.append(phase_item)


        _heat_rate_w_m2 = d.pop("heat_rate_w_m2", UNSET)
        heat_rate_w_m2: list[float | None] | Unset = UNSET
        if _heat_rate_w_m2 is not UNSET:
            heat_rate_w_m2 = []
            for componentsschemas_series_item_data in _heat_rate_w_m2:
                def _parse_componentsschemas_series_item(data: object) -> float | None:
                    if data is None:
                        return data
                    return cast(float | None, data)

                componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

                heat_rate_w_m2.append(componentsschemas_series_item)


        _load_g = d.pop("load_g", UNSET)
        load_g: list[float | None] | Unset = UNSET
        if _load_g is not UNSET:
            load_g = []
            for componentsschemas_series_item_data in _load_g:
                def _parse_componentsschemas_series_item(data: object) -> float | None:
                    if data is None:
                        return data
                    return cast(float | None, data)

                componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

                load_g.append(componentsschemas_series_item)


        _mass_kg = d.pop("mass_kg", UNSET)
        mass_kg: list[float | None] | Unset = UNSET
        if _mass_kg is not UNSET:
            mass_kg = []
            for componentsschemas_series_item_data in _mass_kg:
                def _parse_componentsschemas_series_item(data: object) -> float | None:
                    if data is None:
                        return data
                    return cast(float | None, data)

                componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

                mass_kg.append(componentsschemas_series_item)


        _throttle = d.pop("throttle", UNSET)
        throttle: list[float | None] | Unset = UNSET
        if _throttle is not UNSET:
            throttle = []
            for componentsschemas_series_item_data in _throttle:
                def _parse_componentsschemas_series_item(data: object) -> float | None:
                    if data is None:
                        return data
                    return cast(float | None, data)

                componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

                throttle.append(componentsschemas_series_item)


        _thrust_direction_deg = d.pop("thrust_direction_deg", UNSET)
        thrust_direction_deg: list[float | None] | Unset = UNSET
        if _thrust_direction_deg is not UNSET:
            thrust_direction_deg = []
            for componentsschemas_series_item_data in _thrust_direction_deg:
                def _parse_componentsschemas_series_item(data: object) -> float | None:
                    if data is None:
                        return data
                    return cast(float | None, data)

                componentsschemas_series_item = _parse_componentsschemas_series_item(componentsschemas_series_item_data)

                thrust_direction_deg.append(componentsschemas_series_item)


        trajectory = cls(
            t_s=t_s,
            x_m=x_m,
            y_m=y_m,
            vx_mps=vx_mps,
            vy_mps=vy_mps,
            theta_deg=theta_deg,
            alpha_deg=alpha_deg,
            gamma_deg=gamma_deg,
            q_pa=q_pa,
            mach=mach,
            wind_mps=wind_mps,
            phase=phase,
            heat_rate_w_m2=heat_rate_w_m2,
            load_g=load_g,
            mass_kg=mass_kg,
            throttle=throttle,
            thrust_direction_deg=thrust_direction_deg,
        )


        trajectory.additional_properties = d
        return trajectory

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
