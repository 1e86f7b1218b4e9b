%YAML:1.0!opix
   rows: 3
   cols: 3

---

--   dt:ta: [ 1.0e+03, 0., 639.5, -0.,
[[[[[[[[[[[[[[[[[À[[[reprojectiope00.,[[[[[[[[[[[[[nat