package io.github.cnl.tasks;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.Exploitation;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import org.junit.jupiter.api.Test;

class TaskLearnerTest {

    private static final LearnerConfig CONFIG = LearnerConfig.builder().perceptions(2).neighborhoodMultiplier(2)
            .seed(5).build();

    @Test
    void oneOutput_isExactlyTheConfiguredLearner() {
        TaskLearner t = new TaskLearner(CONFIG, 1);
        ContextLearner plain = new ContextLearner(CONFIG);
        SeededRandom rng = new SeededRandom(3);
        for (int i = 0; i < 300; i++) {
            double[] p = {rng.nextDouble() * 10, rng.nextDouble() * 10};
            double o = p[0] * p[1];
            t.learn(p, new double[] {o});
            plain.learn(p, o);
        }
        assertEquals(plain.statistics(), t.statistics());
        Exploitation e = plain.exploit(new int[] {1}, new double[] {4.5});
        Answer a = t.answer(new Query(new int[] {1}, new double[] {4.5}));
        assertArrayEquals(e.perceptions(), a.perceptions());
        assertArrayEquals(new double[] {e.prediction()}, a.outputs());
        assertArrayEquals(new double[] {plain.predict(new double[] {1, 2})}, t.predict(new double[] {1, 2}));
    }

    @Test
    void severalOutputs_answerAtOutputZerosCompletedPerceptions() {
        TaskLearner t = new TaskLearner(CONFIG, 3);
        assertEquals(3, t.outputs());
        assertEquals(2, t.perceptions());
        assertEquals(CONFIG.seed(), t.learners().get(0).config().seed());
        assertEquals(SeededRandom.derive(CONFIG.seed(), 2), t.learners().get(2).config().seed());
        SeededRandom rng = new SeededRandom(4);
        for (int i = 0; i < 200; i++) {
            double[] p = {rng.nextDouble(), rng.nextDouble()};
            t.learn(p, new double[] {p[0], p[1], p[0] + p[1]});
        }
        Answer a = t.answer(new Query(new int[] {0}, new double[] {0.3}));
        Exploitation first = t.learners().get(0).exploit(new int[] {0}, new double[] {0.3});
        assertArrayEquals(first.perceptions(), a.perceptions());
        assertEquals(first.prediction(), a.output(0));
        assertEquals(t.learners().get(2).predict(first.perceptions()), a.output(2));
        assertEquals(600, t.statistics().learningCycles());
        assertNotEquals(t.learners().get(0).statistics(), t.learners().get(1).statistics());
    }

    @Test
    void malformedInput_isRefused_andNothingIsLearnt() {
        TaskLearner t = new TaskLearner(CONFIG, 2);
        assertEquals("expected 2 outputs, got 1",
                assertThrows(IllegalArgumentException.class, () -> t.learn(new double[] {1, 2}, new double[] {1}))
                        .getMessage());
        assertEquals("output 1 must be finite, got NaN", assertThrows(IllegalArgumentException.class,
                () -> t.learn(new double[] {1, 2}, new double[] {1, Double.NaN})).getMessage());
        assertEquals("perception 0 must be finite, got Infinity", assertThrows(IllegalArgumentException.class,
                () -> t.learn(new double[] {Double.POSITIVE_INFINITY, 2}, new double[] {1, 1})).getMessage());
        assertEquals("expected 2 perceptions, got 3", assertThrows(IllegalArgumentException.class,
                () -> t.learn(new double[] {1, 2, 3}, new double[] {1, 1})).getMessage());
        assertEquals(0, t.statistics().learningCycles());
        assertThrows(IllegalStateException.class, () -> t.predict(new double[] {1, 2}));
        assertEquals("outputs must be >= 1, got 0",
                assertThrows(IllegalArgumentException.class, () -> new TaskLearner(CONFIG, 0)).getMessage());
    }
}
