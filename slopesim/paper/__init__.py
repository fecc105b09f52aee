"""The paper's study (shared/spec/paper.md) on top of the general library.

- :mod:`.postures`: the mid-range, extended and tucked postures of Tables 4-5;
- :mod:`.scenarios`: the Table 6 computed-torque scenarios and Figure 5's flat-ground model;
- :mod:`.baseline`: a plain NumPy implementation, one state per call (Table 7's sense);
- :mod:`.reproduce`: Tables 3-7 and Figures 3-5 side by side with the paper's printed
  values (``paper_values.json``, shipped here), ``slopesim reproduce``.
"""

__all__ = ["postures", "scenarios", "baseline", "reproduce"]
