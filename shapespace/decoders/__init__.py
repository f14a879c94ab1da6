"""The mesh methods, each a `Decoder` (`base`): `linear`, the paper's walks (`walks`: `polygon`,
`averaging`, `exponential`), the least-squares reconstruction (`least_squares`: `lsq`) and the
default choice between two of them (`auto`). `shapespace.methods.METHODS` registers them."""
