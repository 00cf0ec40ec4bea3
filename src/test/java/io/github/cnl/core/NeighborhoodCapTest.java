package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.model.LocalModel;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;

/** The neighbourhood capped in count keeps the valid contexts and the nearest others, in id order. */
class NeighborhoodCapTest {

    @Property(tries = 80, seed = "311")
    void apply_keepsTheValidAndTheNearest(@ForAll @IntRange(min = 1, max = 4) int n,
            @ForAll @IntRange(min = 0, max = 60) int population, @ForAll @IntRange(min = 1, max = 20) int cap,
            @ForAll long seed) {
        SeededRandom random = new SeededRandom(seed);
        ContextLearner owner = new ContextLearner(LearnerConfig.builder().perceptions(n).build());
        double[] p = new double[n];
        double[] span = new double[n];
        for (int i = 0; i < n; i++) {
            p[i] = random.nextDouble();
            span[i] = 0.5 + random.nextDouble();
        }
        List<ContextAgent> all = new ArrayList<>();
        for (int k = 0; k < population; k++) {
            double[] centre = new double[n];
            double[] half = new double[n];
            for (int i = 0; i < n; i++) {
                // coarse centres, so that some contexts are equally near
                centre[i] = Math.round(4 * random.nextDouble()) / 4.0;
                half[i] = 0.1 + Math.round(2 * random.nextDouble()) / 4.0;
            }
            all.add(new ContextAgent(owner, ValidityBox.centred(centre, half), LocalModel.constant(n, new double[] {0})));
        }
        List<ContextAgent> neighbors = new ArrayList<>(all);
        new NeighborhoodCap(cap).apply(neighbors, p, span);

        long valid = all.stream().filter(c -> c.box().contains(p)).count();
        assertEquals(Math.min(population, Math.max(cap, valid)), neighbors.size());
        Comparator<ContextAgent> nearest = Comparator.<ContextAgent>comparingDouble(
                c -> c.box().contains(p) ? -1 : c.box().boxDistance2(null, p, span)).thenComparingLong(ContextAgent::id);
        List<Long> expected = all.stream().sorted(nearest).limit(neighbors.size()).map(ContextAgent::id).sorted()
                .toList();
        assertEquals(expected, neighbors.stream().map(ContextAgent::id).toList());
    }

    @Test
    void cap_isRefusedBelowOne() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> LearnerConfig.builder().neighborhoodCap(-1));
        assertTrue(e.getMessage().contains("neighborhoodCap"), e.getMessage());
    }

    @Test
    void aCapAboveEveryNeighbourhood_changesNothing() {
        LearnerConfig paper = LearnerConfig.builder().perceptions(2).precisionRange(0.05).neighborhoodMultiplier(4)
                .errorMargin(0.05).seed(12).build();
        ContextLearner uncapped = new ContextLearner(paper);
        ContextLearner capped = new ContextLearner(paper.toBuilder().neighborhoodCap(100_000).build());
        ContextLearner tight = new ContextLearner(paper.toBuilder().neighborhoodCap(2).build());
        SeededRandom data = new SeededRandom(5);
        for (int t = 0; t < 1500; t++) {
            double[] p = {data.nextDouble(), data.nextDouble()};
            double y = Math.sin(4 * p[0]) + p[1] * p[1];
            uncapped.learn(p, y);
            capped.learn(p, y);
            tight.learn(p, y);
        }
        assertEquals(uncapped.exportState().contexts().size(), capped.exportState().contexts().size());
        assertArrayEquals(uncapped.exportState().randomState(), capped.exportState().randomState());
        assertTrue(uncapped.statistics().meanNeighborhoodSize() > 3, "the uncapped neighbourhood is larger than 2: "
                + uncapped.statistics().meanNeighborhoodSize());
        assertTrue(tight.statistics().meanNeighborhoodSize() <= 2.5, "at most 2 but for the valid ones: "
                + tight.statistics().meanNeighborhoodSize());
    }
}
