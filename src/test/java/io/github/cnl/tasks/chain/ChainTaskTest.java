package io.github.cnl.tasks.chain;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.tasks.Answer;
import io.github.cnl.tasks.LearningTask;
import io.github.cnl.tasks.TaskDescription;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.arm.JointLimits;
import io.github.cnl.tasks.catalog.TaskCatalog;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class ChainTaskTest {

    @Test
    void aBundledTaskIsRebuiltFromItsDescription() {
        ChainTask task = ChainTask.bundled("panda", null);
        assertEquals("task=urdf, robot=panda, tip=panda_flange", task.description().toString());
        LearningTask again = TaskCatalog.standard().create(task.description());
        assertEquals(task, again);
        assertEquals(List.of("x", "y", "z", "panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4",
                "panda_joint5", "panda_joint6"), again.perceptionNames());
        assertEquals(List.of("panda_joint7"), again.outputNames());
    }

    @Test
    void aTaskFromAUrdfTextCarriesTheTextAndItsTip() {
        String text = UrdfRobot.bundledText("iiwa14");
        ChainTask task = ChainTask.fromUrdf(text, "iiwa_link_7");
        assertEquals(text, task.description().get("urdf"));
        ChainTask again = (ChainTask) TaskCatalog.standard().create(task.description());
        double[] q = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
        assertArrayEquals(task.chain().position(q), again.chain().position(q), 0);
        assertEquals("iiwa_link_7", again.chain().tip());
    }

    @Test
    void aDescriptionNeedsExactlyOneSource() {
        String both = assertThrows(IllegalArgumentException.class, () -> ChainTask.fromDescription(TaskDescription.of(
                "task", "urdf", "robot", "panda", "urdf", "<robot/>"))).getMessage();
        assertTrue(both.contains("exactly one of \"robot\""), both);
        assertThrows(IllegalArgumentException.class, () -> ChainTask.fromDescription(TaskDescription.of("task", "urdf")));
        String unknown = assertThrows(IllegalArgumentException.class, () -> ChainTask.fromDescription(TaskDescription.of(
                "task", "urdf", "robot", "panda", "joints", "7"))).getMessage();
        assertTrue(unknown.contains("unknown key joints"), unknown);
    }

    @Test
    void samplesAndGoalsAreDrawnUniformlyWithinTheLimits() {
        ChainTask task = ChainTask.bundled("panda", null);
        JointLimits limits = task.limits();
        VectorSource samples = task.exploration(new SplittableRandom(3));
        SplittableRandom same = new SplittableRandom(3);
        for (int i = 0; i < 200; i++) {
            double[] q = samples.next();
            assertTrue(limits.contains(q));
            assertArrayEquals(limits.sample(same), q, 0);
        }
        VectorSource goals = task.goals(new SplittableRandom(4));
        SplittableRandom postures = new SplittableRandom(4);
        for (int i = 0; i < 50; i++) {
            double[] g = goals.next();
            assertArrayEquals(task.chain().position(limits.sample(postures)), g, 0);
            assertTrue(task.reachable(g));
        }
        assertFalse(task.reachable(new double[] {0, 0, task.chain().totalLength() * 1.01}));
    }

    @Test
    void anAnswerIsScoredInMetresAndInShares() {
        ChainTask task = ChainTask.bundled("ur5e", null);
        double[] q = {0.1, -0.5, 0.9, 0.2, -0.3, 0.4};
        double[] p = task.perceptions(q);
        assertEquals(8, p.length);
        assertArrayEquals(task.chain().position(q), new double[] {p[0], p[1], p[2]}, 0);
        Answer answer = new Answer(p, task.outputs(q));
        assertArrayEquals(q, task.posture(answer), 0);
        double[] goal = {p[0] + 0.003, p[1], p[2] - 0.004};
        assertEquals(0.005, task.distance(goal, answer), 1e-15);
        assertEquals(0.005 / (2 * task.chain().totalLength()), task.error(goal, answer), 1e-15);
    }

    @Test
    void anAnswerOutsideTheLimits_isThePostureWithinThem() {
        ChainTask task = ChainTask.bundled("panda", null);
        JointLimits limits = task.chain().jointLimits();
        double[] q = limits.lowerBounds();
        q[3] = limits.lower(3) - 0.2;
        q[6] = limits.upper(6) + 0.3;
        double[] p = task.perceptions(q);
        double[] posture = task.posture(new Answer(p, task.outputs(q)));
        assertTrue(limits.contains(posture));
        assertEquals(limits.lower(3), posture[3]);
        assertEquals(limits.upper(6), posture[6]);
        assertEquals(q[0], posture[0]);
    }

    @Test
    void aChainIsAKinematicTaskInMetres() {
        ChainTask task = ChainTask.bundled("iiwa14", null);
        assertTrue(task.lengthsInMetres());
        assertEquals(2 * task.chain().totalLength(), task.errorScale());
        assertEquals(task.chain(), task.arm());
    }

    @Test
    void aChainOfOneJointIsNoTask() {
        String one = "<robot name=\"o\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"continuous\">"
                + "<parent link=\"a\"/><child link=\"b\"/><origin xyz=\"1 0 0\"/><axis xyz=\"0 0 1\"/></joint></robot>";
        assertTrue(assertThrows(UrdfException.class, () -> ChainTask.fromUrdf(one, null)).getMessage()
                .contains(">= 2 movable joints"));
    }
}
