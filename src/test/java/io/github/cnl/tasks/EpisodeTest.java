package io.github.cnl.tasks;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The generic runner on tasks defined here, outside the library. */
class EpisodeTest {

    /** An affine function of two inputs: context agents' local models fit it exactly. */
    private static final FunctionTask PLANE = new FunctionTask(2, List.of(x -> 3 * x[0] - 2 * x[1] + 1));
    /** Two smooth outputs of three inputs. */
    private static final FunctionTask TWO_OUTPUTS = new FunctionTask(3,
            List.of(x -> x[0] + x[1] * x[2], x -> Math.sin(3 * x[0]) - 2 * x[2]));

    private static Episode episode(FunctionTask task, int cycles, long seed) {
        LearnerConfig config = LearnerConfig.builder().perceptions(task.perceptions()).errorMargin(0.02)
                .precisionRange(0.1).build();
        Protocol protocol = Protocol.builder().learningCycles(cycles).exploitationCycles(300).build();
        return new Episode(config, task, protocol, seed);
    }

    /** The mean absolute deviation of output k from its mean over many uniform inputs: predicting a constant. */
    private static double constantBaseline(FunctionTask task, int output) {
        SeededRandom rng = new SeededRandom(99);
        VectorSource xs = task.exploration(rng);
        double[] values = new double[5000];
        double mean = 0;
        for (int i = 0; i < values.length; i++) {
            values[i] = task.truth(output, xs.next());
            mean += values[i] / values.length;
        }
        double mad = 0;
        for (double v : values) {
            mad += Math.abs(v - mean) / values.length;
        }
        return mad;
    }

    @Test
    void affineFunction_isLearntFarBelowAConstantPrediction() {
        EpisodeOutcome o = episode(PLANE, 1500, 5).run();
        double baseline = constantBaseline(PLANE, 0);
        assertTrue(o.meanError() < baseline / 5, "mean error " + o.meanError() + " vs constant " + baseline);
        assertEquals(1500, o.learner().learningCycles());
        assertTrue(o.learner().contextsAlive() > 0);
    }

    @Test
    void twoOutputs_bothLearnt_andCountersAddUpOverTheOutputs() {
        EpisodeTrace t = episode(TWO_OUTPUTS, 2000, 8).trace();
        double[][] sums = new double[2][1];
        List<double[]> goals = t.goals();
        for (int g = 0; g < goals.size(); g++) {
            Answer a = t.answers().get(g);
            assertEquals(2, a.outputs().length);
            assertArrayEquals(goals.get(g), a.perceptions(), "every input was given");
            for (int k = 0; k < 2; k++) {
                sums[k][0] += Math.abs(a.output(k) - TWO_OUTPUTS.truth(k, goals.get(g))) / goals.size();
            }
        }
        for (int k = 0; k < 2; k++) {
            double baseline = constantBaseline(TWO_OUTPUTS, k);
            assertTrue(sums[k][0] < baseline / 5, "output " + k + ": " + sums[k][0] + " vs constant " + baseline);
        }
        assertEquals(2000, t.outcome().learner().learningCycles(), "one learner of both outputs");
        assertEquals(2, t.learner().learner().outputs());
    }

    @Test
    void sameEpisode_sameOutcome_otherSeed_otherOutcome() {
        Episode e = episode(PLANE, 400, 21);
        assertEquals(e.run().withoutTimes(), e.run().withoutTimes());
        assertEquals(e.run().withoutTimes(), e.trace().outcome().withoutTimes());
        assertNotEquals(e.run().meanError(), e.withSeed(22).run().meanError());
    }

    @Test
    void trace_learnsTheExplorationStream_andScoresTheGoalStream() {
        Episode e = episode(PLANE, 300, 33);
        EpisodeTrace t = e.trace();
        VectorSource exploration = PLANE.exploration(new SeededRandom(SeededRandom.derive(33, Episode.EXPLORATION_STREAM)));
        for (double[] sample : t.samples()) {
            assertArrayEquals(exploration.next(), sample);
        }
        VectorSource goals = PLANE.goals(new SeededRandom(SeededRandom.derive(33, Episode.GOAL_STREAM)));
        double[] errors = t.errors();
        double mean = 0;
        for (int g = 0; g < errors.length; g++) {
            double[] goal = goals.next();
            assertArrayEquals(goal, t.goals().get(g));
            assertTrue(PLANE.reachable(goal));
            assertEquals(PLANE.error(goal, t.answers().get(g)), errors[g]);
            mean += errors[g] / errors.length;
        }
        assertEquals(mean, t.outcome().meanError(), 1e-15);
        assertEquals(300, t.samples().size());
        assertEquals(300, errors.length);
    }

    @Test
    void learn_isTheLearningPhaseOfTheRun() {
        Episode e = episode(TWO_OUTPUTS, 250, 44);
        assertEquals(e.run().learner(), e.learn().statistics());
        assertEquals(e.trace().learner().answer(TWO_OUTPUTS.query(new double[] {0.1, 0.2, 0.3})),
                e.learn().answer(TWO_OUTPUTS.query(new double[] {0.1, 0.2, 0.3})));
    }

    @Test
    void learnerSeed_derivesFromTheEpisodeSeed() {
        Episode e = episode(PLANE, 10, 77);
        assertEquals(SeededRandom.derive(77, Episode.LEARNER_STREAM), e.learner().seed());
        assertEquals(SeededRandom.derive(78, Episode.LEARNER_STREAM), e.withSeed(78).learner().seed());
        assertEquals(SeededRandom.derive(77, Episode.LEARNER_STREAM),
                e.trace().learner().learner().config().seed());
    }

    @Test
    void configOfAnotherTask_isRefused() {
        LearnerConfig three = LearnerConfig.builder().perceptions(3).build();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new Episode(three, PLANE, Protocol.paper(), 1));
        assertEquals("learner must have the task's 2 perceptions (x0, x1), got 3", e.getMessage());
    }

    @Test
    void closedLoop_isRefusedBeforeAnyWork() {
        LearnerConfig config = LearnerConfig.builder().perceptions(2).build();
        Episode e = new Episode(config, PLANE, Protocol.builder().attempts(3).build(), 1);
        IllegalArgumentException x = assertThrows(IllegalArgumentException.class, e::run);
        assertTrue(x.getMessage().startsWith("protocol.attempts = 3 asks for a closed loop"), x.getMessage());
    }
}
