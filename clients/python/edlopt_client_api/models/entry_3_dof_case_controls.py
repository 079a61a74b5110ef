from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.entry_control import EntryControl





T = TypeVar("T", bound="Entry3DofCaseControls")



@_attrs_define
class Entry3DofCaseControls:
    """ 
        Attributes:
            node_interval_s (float): the control grid's node spacing (s)
            max_time_s (float): the grid's span (s)
            alpha (EntryControl | Unset): A control's box or fixed value (deg), its rate limit (deg/s) and its first guess.
            bank (EntryControl | Unset): A control's box or fixed value (deg), its rate limit (deg/s) and its first guess.
            rate_weight (float | None | Unset): weight of the control-rate regulariser (s/rad^2; 0 or absent: off)
     """

    node_interval_s: float
    max_time_s: float
    alpha: EntryControl | Unset = UNSET
    bank: EntryControl | Unset = UNSET
    rate_weight: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.entry_control import EntryControl # noqa: PLC0415
        node_interval_s = self.node_interval_s

        max_time_s = self.max_time_s

        alpha: dict[str, Any] | Unset = UNSET
        if not isinstance(self.alpha, Unset):
            alpha = self.alpha.to_dict()

        bank: dict[str, Any] | Unset = UNSET
        if not isinstance(self.bank, Unset):
            bank = self.bank.to_dict()

        rate_weight: float | None | Unset
        if isinstance(self.rate_weight, Unset):
            rate_weight = UNSET
        else:
            rate_weight = self.rate_weight


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "node_interval_s": node_interval_s,
            "max_time_s": max_time_s,
        })
        if alpha is not UNSET:
            field_dict["alpha"] = alpha
        if bank is not UNSET:
            field_dict["bank"] = bank
        if rate_weight is not UNSET:
            field_dict["rate_weight"] = rate_weight

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.entry_control import EntryControl # noqa: PLC0415
        d = dict(src_dict)
        node_interval_s = d.pop("node_interval_s")

        max_time_s = d.pop("max_time_s")

        _alpha = d.pop("alpha", UNSET)
        alpha: EntryControl | Unset
        if isinstance(_alpha,  Unset):
            alpha = UNSET
        else:
            alpha = EntryControl.from_dict(_alpha)




        _bank = d.pop("bank", UNSET)
        bank: EntryControl | Unset
        if isinstance(_bank,  Unset):
            bank = UNSET
        else:
            bank = EntryControl.from_dict(_bank)




        def _parse_rate_weight(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        rate_weight = _parse_rate_weight(d.pop("rate_weight", UNSET))


        entry_3_dof_case_controls = cls(
            node_interval_s=node_interval_s,
            max_time_s=max_time_s,
            alpha=alpha,
            bank=bank,
            rate_weight=rate_weight,
        )

        return entry_3_dof_case_controls

