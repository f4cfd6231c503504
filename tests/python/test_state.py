"""FMU state get/set and serialization; two instances in one process."""
import numpy as np

from rated import ideal_inputs

T_S = 1.0 / 45e3
H = T_S / 8
NAMES = ["omega_R", "w_R", "w_R_dot", "M_R", "F_Rz", "p_t", "F_d1", "F_d2", "p_n"]
# a non-ideal wave, instantaneous: the carrier ripple makes the trajectory non-trivial
START = ideal_inputs(phi_m_deg=-60.0, M_L=0.4)


def test_get_set_fmu_state_cs_bit_for_bit(model):
    s = model.slave("state", **START)
    try:
        s.run(0.001, H, NAMES)
        t1 = s.t
        state = s.raw.getFMUstate()
        _, first = s.run(t1 + 0.0005, H, NAMES)
        # change inputs on the way, so a state that ignored them would be caught
        s.set(M_L=0.9, F_N=350.0)
        s.run(s.t + 0.0002, H, NAMES)
        s.raw.setFMUstate(state)
        s.t = t1
        s.set(M_L=0.4, F_N=400.0)
        _, again = s.run(t1 + 0.0005, H, NAMES)
        s.raw.freeFMUstate(state)
    finally:
        s.free()
    assert first.shape == again.shape
    assert np.array_equal(first, again), np.max(np.abs(first - again))


def test_serialize_deserialize_into_a_new_instance_bit_for_bit(model):
    a = model.slave("a", **START)
    b = model.slave("b", **START)
    try:
        a.run(0.001, H, NAMES)
        state = a.raw.getFMUstate()
        blob = a.raw.serializeFMUstate(state)
        a.raw.freeFMUstate(state)
        assert isinstance(blob, bytes) and len(blob) > 0
        t1 = a.t
        _, ref = a.run(t1 + 0.0005, H, NAMES)

        b.run(0.0003, H, NAMES)  # b elsewhere in time; the state must replace all of it
        sb = b.raw.deSerializeFMUstate(blob)
        b.raw.setFMUstate(sb)
        b.raw.freeFMUstate(sb)
        b.t = t1
        _, got = b.run(t1 + 0.0005, H, NAMES)
        # serializing again gives the same bytes (deterministic encoding)
        st2 = b.raw.getFMUstate()
        st1 = a.raw.getFMUstate()
        assert b.raw.serializeFMUstate(st2) == a.raw.serializeFMUstate(st1)
        a.raw.freeFMUstate(st1)
        b.raw.freeFMUstate(st2)
    finally:
        a.free()
        b.free()
    assert np.array_equal(ref, got), np.max(np.abs(ref - got))


def test_get_set_fmu_state_model_exchange(model):
    """ME: the state carries time, continuous states and inputs."""
    order = model.state_names
    x = {"w_R": -0.3e-6, "w_R_dot": 1e-4, "omega_R": 2.0, "theta": 0.4}
    x2 = {"w_R": -0.2e-6, "w_R_dot": 0.0, "omega_R": 3.0, "theta": 1.1}
    m = model.model("me", **START)
    f = m.raw
    try:
        m.set_time(3.7e-6)
        m.set_states([x[k] for k in order])
        d0 = list(m.derivatives())
        out0 = m.get(*NAMES)
        state = f.getFMUstate()
        m.set_time(9e-6)
        m.set_states([x2[k] for k in order])
        m.set(M_L=1.1, F_N=300.0)
        assert list(m.derivatives()) != d0
        f.setFMUstate(state)
        f.freeFMUstate(state)
        assert list(m.derivatives()) == d0
        assert m.get(*NAMES) == out0
    finally:
        m.free()


def test_two_instances_are_independent(model):
    """Two instances, different F_N, stepped interleaved, equal their solo runs."""
    cfg_a = ideal_inputs(phi_m_deg=-60.0, F_N=400.0, M_L=0.4)
    cfg_b = ideal_inputs(phi_m_deg=-60.0, F_N=250.0, M_L=0.2)
    t_end = 0.0006

    def solo(cfg, name):
        s = model.slave(name, **cfg)
        try:
            return s.run(t_end, H, NAMES)[1]
        finally:
            s.free()

    solo_a, solo_b = solo(cfg_a, "solo_a"), solo(cfg_b, "solo_b")
    a, b = model.slave("a", **cfg_a), model.slave("b", **cfg_b)
    rows_a, rows_b = [], []
    try:
        n = int(round(t_end / H))
        for _ in range(n):
            a.step(H)
            b.step(H)
            rows_a.append(a.get(*NAMES))
            rows_b.append(b.get(*NAMES))
    finally:
        a.free()
        b.free()
    assert not np.array_equal(solo_a, solo_b)
    assert np.array_equal(np.array(rows_a), solo_a)
    assert np.array_equal(np.array(rows_b), solo_b)
