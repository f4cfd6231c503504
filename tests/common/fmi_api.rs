//! Every FMI 2.0 function of a loaded FMU binary, looked up by name with
//! the fmi-sys function-pointer types, from the one list of the shell
//! (`fmi2_functions!`). Shared by the ABI tests and the benchmark driver.
#![allow(non_snake_case, dead_code)]
use fmi_sys::fmi2::*;
use libloading::Library;

/// `Option<F>` -> `F`: the fmi-sys types are `Option<unsafe extern "C" fn ..>`.
pub trait OptFn {
    type F;
}
impl<F> OptFn for Option<F> {
    type F = F;
}

macro_rules! api {
    ($($f:ident : $t:ident),* $(,)?) => {
        /// Every FMI 2.0 function of the cdylib, looked up by name.
        pub struct Api { $(pub $f: <$t as OptFn>::F,)* }
        impl Api {
            /// # Safety
            /// `lib` must be an FMI 2.0 binary: each symbol of that name has the standard's type.
            pub unsafe fn load(lib: &Library) -> Api {
                Api { $($f: {
                    let sym = unsafe { lib.get::<$t>(stringify!($f).as_bytes()) }
                        .unwrap_or_else(|e| panic!("{} is not exported: {e}", stringify!($f)));
                    (*sym).unwrap_or_else(|| panic!("{} resolves to NULL", stringify!($f)))
                },)* }
            }
        }
    };
}

fmi2_shell::fmi2_functions!(api);
