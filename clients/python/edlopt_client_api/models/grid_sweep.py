from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.grid_sweep_warm_start import GridSweepWarmStart
from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast

if TYPE_CHECKING:
  from ..models.grid_sweep_parameters_item import GridSweepParametersItem





T = TypeVar("T", bound="GridSweep")



@_attrs_define
class GridSweep:
    """ 
        Attributes:
            kind (Literal['grid']):
            parameters (list[GridSweepParametersItem]): The points are the cartesian product of the values, first parameter
                outermost (at most 1000).
            warm_start (GridSweepWarmStart | Unset): `none`: independent points, in parallel on the workers. `chain`: each
                point starts from the previous result (from the built-in guess if that did not end converged or stalled); an
                `entry_3dof` point from its predecessor's control grid, given as its controls' `guess_deg`. Default:
                GridSweepWarmStart.NONE.
     """

    kind: Literal['grid']
    parameters: list[GridSweepParametersItem]
    warm_start: GridSweepWarmStart | Unset = GridSweepWarmStart.NONE
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.grid_sweep_parameters_item import GridSweepParametersItem # noqa: PLC0415
        kind = self.kind

        parameters = []
        for parameters_item_data in self.parameters:
            parameters_item = parameters_item_data.to_dict()
            parameters.append(parameters_item)



        warm_start: str | Unset = UNSET
        if not isinstance(self.warm_start, Unset):
            warm_start = self.warm_start.value



        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "kind": kind,
            "parameters": parameters,
        })
        if warm_start is not UNSET:
            field_dict["warm_start"] = warm_start

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.grid_sweep_parameters_item import GridSweepParametersItem # noqa: PLC0415
        d = dict(src_dict)
        kind = cast(Literal['grid'] , d.pop("kind"))
        if kind != 'grid':
            raise ValueError(f"kind must match const 'grid', got '{kind}'")

        parameters = []
        _parameters = d.pop("parameters")
        for parameters_item_data in (_parameters):
            parameters_item = GridSweepParametersItem.from_dict(parameters_item_data)



            parameters.append(parameters_item)


        _warm_start = d.pop("warm_start", UNSET)
        warm_start: GridSweepWarmStart | Unset
        if isinstance(_warm_start,  Unset):
            warm_start = UNSET
        else:
            warm_start = GridSweepWarmStart(_warm_start)




        grid_sweep = cls(
            kind=kind,
            parameters=parameters,
            warm_start=warm_start,
        )


        grid_sweep.additional_properties = d
        return grid_sweep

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
