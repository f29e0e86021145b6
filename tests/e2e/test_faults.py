"""Injected Vulkan failures (SHADELAB_FAULTS) in headless runs: device loss at submit and
out-of-memory at every allocation of a render each end in one clear line and exit code 1,
never a crash or a hang."""
import os

import common
from common import run


class InjectedFaults(common.TempDirTestCase):
    def render(self, faults, *extra):
        output = self.path("out.png")
        result = run("render", "--size", "32x24", "--frames", "4", "--validation", *extra,
                     "-o", output, env=common.test_environment({"SHADELAB_FAULTS": faults}),
                     timeout=120)
        errors = [line for line in result.stderr.splitlines() if not line.startswith(
            "shadelab: warning:") and not line.startswith("shadelab: validation")]
        return result, errors, output

    def test_device_lost_at_any_submit_is_a_clean_error(self):
        for call in range(1, 6):  # the upload, then each frame
            with self.subTest(submit=call):
                result, errors, output = self.render("submit=device-lost@%d" % call)
                self.assertEqual(result.returncode, 1, result.stderr)
                self.assertEqual(len(errors), 1, result.stderr)
                self.assertIn("VK_ERROR_DEVICE_LOST", errors[0])
                self.assertFalse(os.path.exists(output))

    def test_out_of_device_memory_at_any_allocation_is_a_clean_error(self):
        # A render allocates a dozen or so memory objects: scene buffers, staging, frame
        # buffers, targets, readback. Fail each in turn until one run gets through.
        for call in range(1, 40):
            result, errors, output = self.render("allocate=out-of-device-memory@%d" % call)
            if result.returncode == 0:
                self.assertGreater(call, 5)  # there were allocations to fail
                break
            with self.subTest(allocation=call):
                self.assertEqual(result.returncode, 1, result.stderr)
                self.assertEqual(len(errors), 1, result.stderr)
                self.assertIn("VK_ERROR_OUT_OF_DEVICE_MEMORY", errors[0])
                self.assertIn("MiB for ", errors[0])  # says what did not fit
                self.assertFalse(os.path.exists(output))
        else:
            self.fail("every one of 39 allocations failed?")

    def test_malformed_fault_lists_are_usage_errors(self):
        for faults in ("bogus", "submit=device-lost", "submit=device-lost@0", "acquire=lost@3"):
            with self.subTest(faults=faults):
                result, _, _ = self.render(faults)
                self.assertEqual(result.returncode, 2, result.stderr)


if __name__ == "__main__":
    common.main()
