from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import Literal, cast






T = TypeVar("T", bound="ThresholdSweep")



@_attrs_define
class ThresholdSweep:
    """ The largest value of `path` at which the solve succeeds (converged or stalled), by continuation with warm starts and
    step halving down to `min_step`. Planar base cases only (422 on `sweep.kind` for an `entry_3dof` one).

        Attributes:
            kind (Literal['threshold']):
            path (str):
            start (float):
            step (float):
            max_ (float):
            min_step (float | Unset): Defaults to `step`.
     """

    kind: Literal['threshold']
    path: str
    start: float
    step: float
    max_: float
    min_step: float | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        path = self.path

        start = self.start

        step = self.step

        max_ = self.max_

        min_step = self.min_step


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "kind": kind,
            "path": path,
            "start": start,
            "step": step,
            "max": max_,
        })
        if min_step is not UNSET:
            field_dict["min_step"] = min_step

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = cast(Literal['threshold'] , d.pop("kind"))
        if kind != 'threshold':
            raise ValueError(f"kind must match const 'threshold', got '{kind}'")

        path = d.pop("path")

        start = d.pop("start")

        step = d.pop("step")

        max_ = d.pop("max")

        min_step = d.pop("min_step", UNSET)

        threshold_sweep = cls(
            kind=kind,
            path=path,
            start=start,
            step=step,
            max_=max_,
            min_step=min_step,
        )


        threshold_sweep.additional_properties = d
        return threshold_sweep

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
