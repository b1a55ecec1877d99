"""The Dormand--Prince 8(5,3) Runge--Kutta pair ("DOP853") as data, and its step on vectorised states.

The coefficients are those of Hairer's code DOP853 [1]_ (section II.5 and appendix of [2]_), the
8th-order method of Prince and Dormand [3]_ with error estimators of orders 5 and 3 and a 7th-order
continuous extension; SciPy's ``solve_ivp(method="DOP853")`` uses the same table. They are kept here as
data (the decimal expansions of the code) so that the batch integrator does not depend on a private
module of another library; the tests check the order conditions of the table (every rooted tree up to
order 8) and the convergence order of a step on an ODE with a known solution.

A state array ``y`` has the systems on its first axis, ``(b, size)``; ``rhs(y)`` is autonomous and
returns the same shape. The step-size control is that of [2]_ (section II.4) and SciPy's explicit
Runge--Kutta solvers: safety 0.9, factors within [0.2, 10], error exponent ``-1/8``.

References
----------
.. [1] E. Hairer and G. Wanner, DOP853 (Fortran code, version of 2004), http://www.unige.ch/~hairer/software.html.
.. [2] E. Hairer, S. P. Norsett and G. Wanner, Solving Ordinary Differential Equations I: Nonstiff Problems,
   2nd ed., Springer 1993, sections II.2-II.6.
.. [3] P. J. Prince and J. R. Dormand, "High order embedded Runge-Kutta formulae", J. Comput. Appl. Math.
   7 (1981) 67-75; J. R. Dormand and P. J. Prince, "A family of embedded Runge-Kutta formulae",
   J. Comput. Appl. Math. 6 (1980) 19-26.
"""

from __future__ import annotations

import numpy as np

__all__ = ["N_STAGES", "C", "A", "B", "E3", "E5", "D", "SAFETY", "MIN_FACTOR", "MAX_FACTOR", "ERROR_EXPONENT",
           "initial_step", "step", "error_norm", "dense_coefficients", "interpolate"]

N_STAGES = 12
N_STAGES_EXTENDED = 16
INTERPOLATOR_POWER = 7
SAFETY, MIN_FACTOR, MAX_FACTOR = 0.9, 0.2, 10.0
ERROR_EXPONENT = -1.0 / 8.0  # the error estimate is of order 7

# Nodes c_i of the 16 stages (12 of the step, the 13th at the new point, 3 more for dense output).
C = np.array([
    0.0,
    0.526001519587677318785587544488e-01,
    0.789002279381515978178381316732e-01,
    0.118350341907227396726757197510,
    0.281649658092772603273242802490,
    0.333333333333333333333333333333,
    0.25,
    0.307692307692307692307692307692,
    0.651282051282051282051282051282,
    0.6,
    0.857142857142857142857142857142,
    1.0,
    1.0,
    0.1,
    0.2,
    0.777777777777777777777777777778,
])

# Nonzero entries a_ij of the extended Runge--Kutta matrix, row i: {j: a_ij}; row 12 is the weights b.
_A_ROWS = {
    1: {0: 5.26001519587677318785587544488e-2},
    2: {0: 1.97250569845378994544595329183e-2, 1: 5.91751709536136983633785987549e-2},
    3: {0: 2.95875854768068491816892993775e-2, 2: 8.87627564304205475450678981324e-2},
    4: {
        0: 2.41365134159266685502369798665e-1, 2: -8.84549479328286085344864962717e-1,
        3: 9.24834003261792003115737966543e-1,
    },
    5: {
        0: 3.7037037037037037037037037037e-2, 3: 1.70828608729473871279604482173e-1,
        4: 1.25467687566822425016691814123e-1,
    },
    6: {
        0: 3.7109375e-2, 3: 1.70252211019544039314978060272e-1, 4: 6.02165389804559606850219397283e-2,
        5: -1.7578125e-2,
    },
    7: {
        0: 3.70920001185047927108779319836e-2, 3: 1.70383925712239993810214054705e-1,
        4: 1.07262030446373284651809199168e-1, 5: -1.53194377486244017527936158236e-2,
        6: 8.27378916381402288758473766002e-3,
    },
    8: {
        0: 6.24110958716075717114429577812e-1, 3: -3.36089262944694129406857109825,
        4: -8.68219346841726006818189891453e-1, 5: 2.75920996994467083049415600797e1,
        6: 2.01540675504778934086186788979e1, 7: -4.34898841810699588477366255144e1,
    },
    9: {
        0: 4.77662536438264365890433908527e-1, 3: -2.48811461997166764192642586468,
        4: -5.90290826836842996371446475743e-1, 5: 2.12300514481811942347288949897e1,
        6: 1.52792336328824235832596922938e1, 7: -3.32882109689848629194453265587e1,
        8: -2.03312017085086261358222928593e-2,
    },
    10: {
        0: -9.3714243008598732571704021658e-1, 3: 5.18637242884406370830023853209,
        4: 1.09143734899672957818500254654, 5: -8.14978701074692612513997267357,
        6: -1.85200656599969598641566180701e1, 7: 2.27394870993505042818970056734e1,
        8: 2.49360555267965238987089396762, 9: -3.0467644718982195003823669022,
    },
    11: {
        0: 2.27331014751653820792359768449, 3: -1.05344954667372501984066689879e1,
        4: -2.00087205822486249909675718444, 5: -1.79589318631187989172765950534e1,
        6: 2.79488845294199600508499808837e1, 7: -2.85899827713502369474065508674,
        8: -8.87285693353062954433549289258, 9: 1.23605671757943030647266201528e1,
        10: 6.43392746015763530355970484046e-1,
    },
    12: {
        0: 5.42937341165687622380535766363e-2, 5: 4.45031289275240888144113950566,
        6: 1.89151789931450038304281599044, 7: -5.8012039600105847814672114227, 8: 3.1116436695781989440891606237e-1,
        9: -1.52160949662516078556178806805e-1, 10: 2.01365400804030348374776537501e-1,
        11: 4.47106157277725905176885569043e-2,
    },
    13: {
        0: 5.61675022830479523392909219681e-2, 6: 2.53500210216624811088794765333e-1,
        7: -2.46239037470802489917441475441e-1, 8: -1.24191423263816360469010140626e-1,
        9: 1.5329179827876569731206322685e-1, 10: 8.20105229563468988491666602057e-3,
        11: 7.56789766054569976138603589584e-3, 12: -8.298e-3,
    },
    14: {
        0: 3.18346481635021405060768473261e-2, 5: 2.83009096723667755288322961402e-2,
        6: 5.35419883074385676223797384372e-2, 7: -5.49237485713909884646569340306e-2,
        10: -1.08347328697249322858509316994e-4, 11: 3.82571090835658412954920192323e-4,
        12: -3.40465008687404560802977114492e-4, 13: 1.41312443674632500278074618366e-1,
    },
    15: {
        0: -4.28896301583791923408573538692e-1, 5: -4.69762141536116384314449447206,
        6: 7.68342119606259904184240953878, 7: 4.06898981839711007970213554331,
        8: 3.56727187455281109270669543021e-1, 12: -1.39902416515901462129418009734e-3,
        13: 2.9475147891527723389556272149, 14: -9.15095847217987001081870187138,
    },
}

# The embedded 3rd-order weights bhat3 (nonzero entries): E3 = b - bhat3 over the 13 stages.
_BHAT3 = {
    0: 0.244094488188976377952755905512, 8: 0.733846688281611857341361741547,
    11: 0.220588235294117647058823529412e-1,
}
# The 5th-order error estimator E5 = b - bhat5 (the code's ER), over the 13 stages.
_E5 = {
    0: 0.1312004499419488073250102996e-1,
    5: -0.1225156446376204440720569753e+1,
    6: -0.4957589496572501915214079952,
    7: 0.1664377182454986536961530415e+1,
    8: -0.3503288487499736816886487290,
    9: 0.3341791187130174790297318841,
    10: 0.8192320648511571246570742613e-1,
    11: -0.2235530786388629525884427845e-1,
}
# Coefficients of the 4 higher terms of the 7th-order continuous extension, over the 16 stages.
_D_ROWS = {
    0: {
        0: -0.84289382761090128651353491142e+1, 5: 0.56671495351937776962531783590,
        6: -0.30689499459498916912797304727e+1, 7: 0.23846676565120698287728149680e+1,
        8: 0.21170345824450282767155149946e+1, 9: -0.87139158377797299206789907490,
        10: 0.22404374302607882758541771650e+1, 11: 0.63157877876946881815570249290,
        12: -0.88990336451333310820698117400e-1, 13: 0.18148505520854727256656404962e+2,
        14: -0.91946323924783554000451984436e+1, 15: -0.44360363875948939664310572000e+1,
    },
    1: {
        0: 0.10427508642579134603413151009e+2, 5: 0.24228349177525818288430175319e+3,
        6: 0.16520045171727028198505394887e+3, 7: -0.37454675472269020279518312152e+3,
        8: -0.22113666853125306036270938578e+2, 9: 0.77334326684722638389603898808e+1,
        10: -0.30674084731089398182061213626e+2, 11: -0.93321305264302278729567221706e+1,
        12: 0.15697238121770843886131091075e+2, 13: -0.31139403219565177677282850411e+2,
        14: -0.93529243588444783865713862664e+1, 15: 0.35816841486394083752465898540e+2,
    },
    2: {
        0: 0.19985053242002433820987653617e+2, 5: -0.38703730874935176555105901742e+3,
        6: -0.18917813819516756882830838328e+3, 7: 0.52780815920542364900561016686e+3,
        8: -0.11573902539959630126141871134e+2, 9: 0.68812326946963000169666922661e+1,
        10: -0.10006050966910838403183860980e+1, 11: 0.77771377980534432092869265740,
        12: -0.27782057523535084065932004339e+1, 13: -0.60196695231264120758267380846e+2,
        14: 0.84320405506677161018159903784e+2, 15: 0.11992291136182789328035130030e+2,
    },
    3: {
        0: -0.25693933462703749003312586129e+2, 5: -0.15418974869023643374053993627e+3,
        6: -0.23152937917604549567536039109e+3, 7: 0.35763911791061412378285349910e+3,
        8: 0.93405324183624310003907691704e+2, 9: -0.37458323136451633156875139351e+2,
        10: 0.10409964950896230045147246184e+3, 11: 0.29840293426660503123344363579e+2,
        12: -0.43533456590011143754432175058e+2, 13: 0.96324553959188282948394950600e+2,
        14: -0.39177261675615439165231486172e+2, 15: -0.14972683625798562581422125276e+3,
    },
}


def _matrix(rows: dict, shape: tuple[int, int]) -> np.ndarray:
    out = np.zeros(shape)
    for i, row in rows.items():
        for j, value in row.items():
            out[i, j] = value
    return out


A = _matrix(_A_ROWS, (N_STAGES_EXTENDED, N_STAGES_EXTENDED))
B = A[N_STAGES, :N_STAGES].copy()
E3 = np.concatenate([B, [0.0]])
for _i, _value in _BHAT3.items():
    E3[_i] -= _value
E5 = _matrix({0: _E5}, (1, N_STAGES + 1))[0]
D = _matrix(_D_ROWS, (INTERPOLATOR_POWER - 3, N_STAGES_EXTENDED))
for _array in (C, A, B, E3, E5, D):
    _array.setflags(write=False)
_A_STEP = A[:N_STAGES, :N_STAGES]
_A_EXTRA = A[N_STAGES + 1:]


def _combine(weights: np.ndarray, K: np.ndarray) -> np.ndarray:
    """``sum_s weights[s] K[s]`` for stage derivatives ``K`` ``(s, b, size)`` (one matrix product)."""
    return (weights @ K.reshape(K.shape[0], -1)).reshape(K.shape[1:])


def _rms(x):
    return np.sqrt(np.mean(x * x, axis=1))


def initial_step(rhs, y0, f0, direction: float, interval: float, rtol: float, atol: float) -> np.ndarray:
    """The starting step of [2]_ (section II.4, as SciPy's ``select_initial_step``), per system."""
    scale = atol + np.abs(y0) * rtol
    d0, d1 = _rms(y0 / scale), _rms(f0 / scale)
    h0 = np.where((d0 < 1e-5) | (d1 < 1e-5), 1e-6, 0.01 * d0 / np.where(d1 > 0.0, d1, 1.0))
    h0 = np.minimum(h0, interval)
    f1 = rhs(y0 + (h0 * direction)[:, None] * f0)
    d2 = _rms((f1 - f0) / scale) / h0
    big = np.maximum(d1, d2)
    h1 = np.where(big <= 1e-15, np.maximum(1e-6, h0 * 1e-3),
                  (0.01 / np.where(big > 1e-15, big, 1.0)) ** (1.0 / 8.0))
    return np.minimum(np.minimum(100.0 * h0, h1), interval)


def step(rhs, y, f, h):
    """One step of signed sizes ``h`` ``(b,)`` from ``y`` with ``f = rhs(y)``: the 13 stage derivatives
    ``K`` ``(13, b, size)`` (the last one at the new state) and the new state."""
    K = np.empty((N_STAGES + 1,) + y.shape)
    K[0] = f
    hh = h[:, None]
    for s in range(1, N_STAGES):
        K[s] = rhs(y + hh * _combine(_A_STEP[s, :s], K[:s]))
    y_new = y + hh * _combine(B, K[:N_STAGES])
    K[N_STAGES] = rhs(y_new)
    return K, y_new


def error_norm(K, h, scale):
    """The combined 5th/3rd-order error estimate of DOP853, an RMS norm relative to ``scale``, per system."""
    err5 = _combine(E5, K) / scale
    err3 = _combine(E3, K) / scale
    e5, e3 = np.sum(err5 * err5, axis=1), np.sum(err3 * err3, axis=1)
    denominator = e5 + 0.01 * e3
    safe = np.where(denominator > 0.0, denominator, 1.0)
    return np.where(denominator > 0.0, np.abs(h) * e5 / np.sqrt(safe * scale.shape[1]), 0.0)


def dense_coefficients(rhs, K, y_old, y_new, h):
    """The 7 coefficient rows ``F`` ``(7, b, size)`` of the continuous extension over a step (3 more
    right-hand sides)."""
    K_ext = np.concatenate([K, np.empty((N_STAGES_EXTENDED - N_STAGES - 1,) + y_old.shape)])
    hh = h[:, None]
    for j, a in enumerate(_A_EXTRA):
        s = N_STAGES + 1 + j
        K_ext[s] = rhs(y_old + hh * _combine(a[:s], K_ext[:s]))
    delta = y_new - y_old
    F = np.empty((INTERPOLATOR_POWER,) + y_old.shape)
    F[0] = delta
    F[1] = hh * K_ext[0] - delta
    F[2] = 2.0 * delta - hh * (K[N_STAGES] + K_ext[0])
    F[3:] = hh[None] * (D @ K_ext.reshape(K_ext.shape[0], -1)).reshape((D.shape[0],) + y_old.shape)
    return F


def interpolate(F, y_old, x):
    """The continuous extension at the local times ``x`` ``(b,)`` in ``[0, 1]`` of the step."""
    y = np.zeros_like(y_old)
    xx = x[:, None]
    for i, f in enumerate(F[::-1]):
        y += f
        y *= xx if i % 2 == 0 else 1.0 - xx
    return y + y_old
