"""snakesweep.Simulation: save/restore and clone continue bit for bit, a quench of k changes
the motion, the GIL is released while C++ runs, and Ctrl-C stops a long call cleanly."""
import os
import signal
import threading
import time
import unittest

import numpy as np

import snakesweep


def same(a, b):
    return all(np.array_equal(a[k], b[k]) for k in ("phi", "omega", "x", "torque", "com", "com_velocity"))


class Simulation(unittest.TestCase):
    def test_save_and_restore_continue_as_the_uninterrupted_run(self):
        straight = snakesweep.Simulation(cars=3, k=1.5)
        straight.advance(3)
        s = snakesweep.Simulation(cars=3, k=1.5)
        s.advance(1.5)
        state = s.save_state()
        s.advance(0.7)  # a detour, undone by the restore
        s.set_drive(k=0.2)
        s.restore_state(state)
        s.set_drive(k=1.5)
        s.advance(1.5)
        self.assertEqual(s.steps, straight.steps)
        self.assertTrue(same(s.observe(), straight.observe()))
        twin = straight.clone()
        straight.advance(0.5)
        twin.advance(0.5)
        self.assertTrue(same(twin.observe(), straight.observe()))

    def test_a_quench_a_kick_and_a_slope_change_the_motion(self):
        a = snakesweep.Simulation(cars=2, k=2)
        a.advance(4)
        b = a.clone()
        b.set_drive(k=0.1)
        self.assertEqual((b.k, b.a), (0.1, 1.0))
        b.perturb_wheel(0, dx=0.3)
        b.set_slope(0.05)
        a.advance(2)
        b.advance(2)
        self.assertFalse(np.array_equal(a.observe()["omega"], b.observe()["omega"]))
        self.assertEqual(a.observe()["omega"].shape, (4,))
        with self.assertRaises(ValueError):
            b.set_slope(3)
        with self.assertRaises(ValueError):
            b.perturb_wheel(9)
        with self.assertRaises(ValueError):
            b.advance(-1)
        t = b.time
        for span in (1e300, float("inf"), float("nan")):  # 1e300 overflowed the step count and did nothing
            with self.assertRaises(ValueError):
                b.advance(span)
        self.assertEqual(b.time, t)
        # the parameter table's ranges: a NaN k ran on with omega NaN and status "ok"
        for kwargs in ({"k": -1.0}, {"k": float("nan")}, {"a": float("inf")}):
            with self.assertRaises(ValueError):
                b.set_drive(**kwargs)
        with self.assertRaises(ValueError):
            b.perturb_wheel(0, dx=float("nan"))
        # step(n): a whole number of steps, within the time limit (step(10**12) ran for hours)
        steps = b.steps
        for bad in (1.5, True, "3"):
            with self.assertRaises(TypeError):
                b.step(bad)
        with self.assertRaisesRegex(ValueError, "n x dt must be <= 1e7 s"):
            b.step(10 ** 12)
        self.assertEqual(b.steps, steps)
        b.step(np.int64(2))
        self.assertEqual(b.steps, steps + 2)
        b.advance(0.2)
        self.assertEqual(b.status, "ok")
        self.assertTrue(np.all(np.isfinite(b.observe()["omega"])))
        other = snakesweep.Simulation(cars=3)
        with self.assertRaises(ValueError):  # a state of another train
            other.restore_state(a.save_state())

    def test_the_gil_is_released_while_a_simulation_runs(self):
        # While C++ simulates in another thread, this thread keeps running Python: with the GIL
        # held it could not count at all until the call returned.
        done = threading.Event()
        counted = [0]

        def work():
            snakesweep.simulate(cars=5, duration=20)
            done.set()

        t = threading.Thread(target=work)
        t.start()
        while not done.is_set():
            counted[0] += 1
        t.join()
        self.assertGreater(counted[0], 10000)

    def test_ctrl_c_stops_a_long_call_cleanly(self):
        s = snakesweep.Simulation(cars=5)
        threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
        t0 = time.monotonic()
        with self.assertRaises(KeyboardInterrupt):
            s.advance(100000)  # about half an hour
        self.assertLess(time.monotonic() - t0, 20)
        steps = s.steps
        s.advance(0.1)  # the simulation stays valid
        self.assertEqual(s.steps, steps + 50)
        self.assertEqual(s.status, "ok")
        threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
        with self.assertRaises(KeyboardInterrupt):
            snakesweep.simulate(cars=5, duration=5000, record_rate=10)  # about a minute
        # Python's own handler is back: a Ctrl-C now is Python's KeyboardInterrupt
        with self.assertRaises(KeyboardInterrupt):
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(1)


if __name__ == "__main__":
    unittest.main()
