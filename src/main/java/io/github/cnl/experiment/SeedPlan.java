package io.github.cnl.experiment;

import io.github.cnl.core.SeededRandom;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collection;
import java.util.List;

/**
 * How many experiences each cell gets and the seed of each: {@code SeededRandom.derive(baseSeed,
 * cell values..., episode)}. A seed depends on the cell's values and the episode number only, not on
 * the cell's place in a grid, the order of the lists, the thread count or the finishing order.
 *
 * @param baseSeed the sweep's seed
 * @param episodes experiences per cell, at least 1
 */
public record SeedPlan(long baseSeed, int episodes) {

    /**
     * Validates the plan.
     *
     * @param baseSeed the sweep's seed
     * @param episodes experiences per cell, at least 1
     * @throws IllegalArgumentException if episodes &lt; 1
     */
    public SeedPlan {
        if (episodes < 1) {
            throw new IllegalArgumentException("episodes must be >= 1, got " + episodes);
        }
    }

    /**
     * The seed of one experience.
     *
     * @param cell the cell
     * @param episode the episode number, from 0
     * @return the derived seed
     */
    public long seed(GridCell cell, int episode) {
        long[] key = cell.key();
        long[] indices = Arrays.copyOf(key, key.length + 1);
        indices[key.length] = episode;
        return SeededRandom.derive(baseSeed, indices);
    }

    /**
     * Every experience of the given cells: episodes 0 to episodes - 1 of each.
     *
     * @param cells the cells
     * @return the experiences, sorted by cell then episode, without repeated cells
     */
    public List<PlannedExperience> experiences(Collection<GridCell> cells) {
        List<PlannedExperience> all = new ArrayList<>();
        for (GridCell cell : cells.stream().distinct().sorted().toList()) {
            for (int e = 0; e < episodes; e++) {
                all.add(new PlannedExperience(new ExperienceKey(cell, e), seed(cell, e)));
            }
        }
        return List.copyOf(all);
    }
}
