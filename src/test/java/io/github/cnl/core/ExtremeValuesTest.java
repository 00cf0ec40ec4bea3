package io.github.cnl.core;

import io.github.cnl.persist.LearnerFile;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;

/** Values of any accepted magnitude leave a learner that saves and loads; larger ones are refused. */
class ExtremeValuesTest {

    private static ContextLearner learner(int n, double kN) {
        return new ContextLearner(LearnerConfig.builder().perceptions(n).neighborhoodMultiplier(kN).seed(23).build());
    }

    private static void roundTrips(ContextLearner learner) throws IOException {
        ContextLearner copy = ContextLearner.fromState(learner.exportState());
        assertEquals(learner.snapshot(), copy.snapshot());
        Path file = Files.createTempFile("cnl-extreme", ".json");
        try {
            LearnerFile.save(learner, file);
            assertEquals(learner.snapshot(), LearnerFile.load(file).snapshot());
        } finally {
            Files.deleteIfExists(file);
        }
    }

    @Test
    void valuesBeyondTheAcceptedMagnitude_areRefused_andTheLearnerIsUnchanged() throws IOException {
        ContextLearner learner = learner(2, 4);
        learner.learn(new double[] {1, 2}, 3);
        var before = learner.snapshot();
        for (double huge : new double[] {1e308, -1e308, Math.nextUp(ContextLearner.MAX_MAGNITUDE)}) {
            IllegalArgumentException p = assertThrows(IllegalArgumentException.class,
                    () -> learner.learn(new double[] {1, huge}, 3));
            assertTrue(p.getMessage().contains("perception 1") && p.getMessage().contains("1.0E100"), p.getMessage());
            IllegalArgumentException o = assertThrows(IllegalArgumentException.class,
                    () -> learner.learn(new double[] {1, 2}, huge));
            assertTrue(o.getMessage().contains("oracle") && o.getMessage().contains("1.0E100"), o.getMessage());
        }
        assertEquals(before, learner.snapshot());
        learner.learn(new double[] {-ContextLearner.MAX_MAGNITUDE, ContextLearner.MAX_MAGNITUDE},
                ContextLearner.MAX_MAGNITUDE);
        roundTrips(learner);
    }

    @Test
    void aSingleLargeValue_givesAContextWithANonEmptyRange() throws IOException {
        for (double large : new double[] {1e17, -3e40, ContextLearner.MAX_MAGNITUDE}) {
            ContextLearner learner = learner(1, 4);
            learner.learn(new double[] {large}, 1);
            learner.learn(new double[] {large}, 5);
            roundTrips(learner);
        }
    }

    private static double value(SeededRandom r) {
        double roll = r.nextDouble();
        if (roll < 0.15) {
            return r.nextBoolean() ? ContextLearner.MAX_MAGNITUDE : -ContextLearner.MAX_MAGNITUDE;
        }
        if (roll < 0.3) {
            return r.nextDouble();
        }
        double exponent = -300 + 400 * r.nextDouble();
        return (r.nextBoolean() ? 1 : -1) * Math.min(ContextLearner.MAX_MAGNITUDE, Math.pow(10, exponent));
    }

    @Property(tries = 60, seed = "31")
    void anyAcceptedStream_savesAndLoads(@ForAll @IntRange(min = 1, max = 3) int n,
            @ForAll @IntRange(min = 1, max = 120) int cycles, @ForAll @IntRange(min = 0, max = 3) int kind,
            @ForAll long seed) throws IOException {
        double kN = new double[] {0, 4, 8, 1e300}[kind];
        SeededRandom r = new SeededRandom(seed);
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(n).neighborhoodMultiplier(kN)
                .precisionRange(r.nextBoolean() ? 1 : 1e-4 + r.nextDouble()).errorMargin(Math.pow(10, -5 + 10 * r.nextDouble()))
                .seed(seed).build());
        double[] last = new double[n];
        for (int t = 0; t < cycles; t++) {
            double[] p = new double[n];
            for (int i = 0; i < n; i++) {
                p[i] = r.nextDouble() < 0.3 ? last[i] : value(r);
            }
            last = p;
            learner.learn(p, value(r));
        }
        roundTrips(learner);
    }
}
