"""The energy account shared by the rotor and the moving-mass runs: its checks, its fields, and its integrals
against an independent quadrature of the sampled powers."""

import dataclasses

import numpy as np
import pytest
from scipy.integrate import cumulative_simpson

import hydrosleigh as hs
from hydrosleigh._types import make_trajectory
from hydrosleigh.errors import HydrosleighError
from hydrosleigh.models.driven import DrivenSleigh
from hydrosleigh.models.energy import EnergyAccount, EnergyAccountError
from hydrosleigh.models.laws import TimeLaw
from hydrosleigh.models.moving_mass import MassRun, MovingMassSleigh
from hydrosleigh.models.rotor import DrivenRun

HYDRO = hs.PlanarInertia(J=5.0, L1=1.5, L2=0.9, M=6.1, N=14.2, Z=4.4)
ACCOUNT = ("input_power", "loss_power", "work", "dissipated")


def _trajectory(n=5):
    t = np.linspace(0.0, 1.0, n)
    return make_trajectory(t=t, xi=np.zeros((n, 3)), mu=np.zeros((n, 3)), multipliers=np.zeros((n, 1)),
                           orientation=np.zeros(n), position=np.zeros((n, 2)), energy=np.ones(n),
                           constraint_residual=np.zeros((n, 1)), method="test")


def _fields(n=5):
    return {"trajectory": _trajectory(n), "initial_energy": 1.0, **{name: np.zeros(n) for name in ACCOUNT}}


def _rotor_run(t, **options):
    sleigh = DrivenSleigh(HYDRO, rotor_inertia=1.1, torque=TimeLaw.sine(0.7, 1.7, phase=0.2), damping=[0.3, 0.4])
    return sleigh.trajectory(0.2, 0.6, t, rotor_rate0=0.4, **{"rtol": 1e-12, "atol": 1e-13, **options})


def _mass_run(t, **options):
    sleigh = MovingMassSleigh(HYDRO, 0.7, ("0.3*sin(2*t)", "0.2*cos(2*t)"), damping=[0.2, 0.3])
    return sleigh.trajectory(0.2, 0.5, t, **options)


def test_a_consistent_account_has_zero_residual():
    account = EnergyAccount(**_fields())
    np.testing.assert_array_equal(account.energy_balance_residual, np.zeros(5))
    assert account.max_energy_balance_error == 0.0


@pytest.mark.parametrize("name", ACCOUNT)
def test_a_field_of_the_wrong_length_is_refused_by_name(name):
    fields = _fields()
    fields[name] = np.zeros(4)
    with pytest.raises(EnergyAccountError, match=rf"^{name}: expected shape \(5,\).*got \(4,\)"):
        EnergyAccount(**fields)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("name", ACCOUNT)
def test_a_non_finite_field_is_refused_by_name(name, bad):
    fields = _fields()
    fields[name] = np.zeros(5)
    fields[name][3] = bad
    with pytest.raises(EnergyAccountError, match=rf"^{name}: not finite at t = 0.75"):
        EnergyAccount(**fields)


def test_the_trajectory_energy_and_the_initial_energy_are_checked():
    fields = _fields()
    fields["initial_energy"] = np.nan
    with pytest.raises(EnergyAccountError, match="^initial_energy: not finite"):
        EnergyAccount(**fields)
    fields = _fields()
    fields["trajectory"] = dataclasses.replace(fields["trajectory"], energy=np.array([1.0, 1.0, np.inf, 1.0, 1.0]))
    with pytest.raises(EnergyAccountError, match="^trajectory.energy: not finite at t = 0.5"):
        EnergyAccount(**fields)
    with pytest.raises(EnergyAccountError, match="^trajectory: expected a hydrosleigh Trajectory"):
        EnergyAccount(**{**_fields(), "trajectory": np.zeros(5)})


def test_the_account_is_built_by_keyword_only_and_its_residual_is_not_an_argument():
    fields = _fields()
    with pytest.raises(TypeError):
        EnergyAccount(*fields.values())
    with pytest.raises(TypeError):
        EnergyAccount(**fields, energy_balance_residual=np.zeros(5))


@pytest.mark.parametrize(("kind", "name", "shape"), [
    (DrivenRun, "rotor_torque", (4,)), (DrivenRun, "rotor_rate", (5, 2)), (MassRun, "force", (4, 2)),
    (MassRun, "mass_position", (3,)),
])
def test_the_runs_check_their_own_samples_too(kind, name, shape):
    own = {field.name: np.zeros((5, 2) if kind is MassRun else 5) for field in dataclasses.fields(kind)
           if field.init and field.name not in {f.name for f in dataclasses.fields(EnergyAccount)}}
    kind(**_fields(), **own)  # the consistent record is accepted
    own[name] = np.zeros(shape)
    if shape[:1] == (5,):
        own[name][2] = np.nan
    with pytest.raises(EnergyAccountError, match=f"^{name}: "):
        kind(**_fields(), **own)


@pytest.mark.parametrize("make_run", [_rotor_run, _mass_run], ids=["rotor", "moving mass"])
def test_both_runs_expose_the_same_account(make_run):
    t = np.linspace(-1.0, 6.0, 701)
    run = make_run(t)
    assert isinstance(run, EnergyAccount)
    for name in (*ACCOUNT, "energy_balance_residual"):
        assert getattr(run, name).shape == t.shape, name
    assert run.max_energy_balance_error < 1e-9
    # the integrals from t = 0, against an independent quadrature of the sampled powers (composite Simpson,
    # step 0.01: it agrees to 5e-9 here, the integrals being of order 0.1 to 1)
    zero = np.flatnonzero(t == 0.0)[0]
    for power, integral in ((run.input_power, run.work), (run.loss_power, run.dissipated)):
        forward = cumulative_simpson(power[zero:], x=t[zero:], initial=0.0)
        backward = -cumulative_simpson(power[zero::-1], x=-t[zero::-1], initial=0.0)[::-1]
        np.testing.assert_allclose(integral, np.concatenate([backward[:-1], forward]), atol=2e-8)
    np.testing.assert_allclose(run.energy_balance_residual,
                               run.trajectory.energy - run.initial_energy - run.work + run.dissipated, rtol=0, atol=0)
    assert abs(run.trajectory.energy[zero] - run.initial_energy) < 1e-14 * run.initial_energy


def test_the_same_account_fields_on_both_run_kinds():
    shared = [field.name for field in dataclasses.fields(EnergyAccount)]
    for kind in (DrivenRun, MassRun):
        names = [field.name for field in dataclasses.fields(kind)]
        assert names[:len(shared)] == shared
        assert kind.max_energy_balance_error is EnergyAccount.max_energy_balance_error


@pytest.mark.parametrize("make_run", [_rotor_run, _mass_run], ids=["rotor", "moving mass"])
def test_a_failed_balance_raises(make_run):
    t = np.linspace(0.0, 3.0, 31)
    with pytest.raises(HydrosleighError, match="^energy balance fails by .* more than balance_tolerance = 1e-30"):
        make_run(t, rtol=1e-6, atol=1e-8, balance_tolerance=1e-30)
    run = make_run(t, rtol=1e-6, atol=1e-8, balance_tolerance=None)
    assert run.max_energy_balance_error > 1e-30
    run.check_balance(None)
