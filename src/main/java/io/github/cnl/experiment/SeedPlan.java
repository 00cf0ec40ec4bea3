package io.github.cnl.experiment;

import io.github.cnl.core.SeededRandom;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;

/**
 * How many episodes each cell gets and the seed of each:
 * {@code SeededRandom.derive(baseSeed, h, episode)}, where {@code h} is the first 64 bits of the
 * SHA-256 of the cell's {@linkplain Cell#seedText() seed text}: {@code name=value} for every seed
 * axis whose value differs from its default, sorted by name. So a seed depends on the base seed,
 * the episode and those values only: not on the cell's place in a grid, the order of the lists,
 * the thread count, the finishing order, nor on axes that do not enter the seed (cells differing
 * only there share their seeds: the same postures and goals) or that are at their default (adding
 * an axis later reseeds nothing).
 *
 * @param baseSeed the plan's seed
 * @param episodes episodes per cell, at least 1
 */
public record SeedPlan(long baseSeed, int episodes) {

    /** The version of the rule above, recorded in plan files. */
    public static final int RULE = 2;

    /**
     * Validates the plan.
     *
     * @param baseSeed the plan's seed
     * @param episodes episodes per cell, at least 1
     * @throws IllegalArgumentException if episodes &lt; 1
     */
    public SeedPlan {
        if (episodes < 1) {
            throw new IllegalArgumentException("episodes must be >= 1, got " + episodes);
        }
    }

    /**
     * The seed of one episode.
     *
     * @param cell the cell
     * @param episode the episode number, from 0
     * @return the derived seed
     */
    public long seed(Cell cell, int episode) {
        return SeededRandom.derive(baseSeed, cell.seedHash(), episode);
    }

    /**
     * Every episode of the given cells: episodes 0 to episodes - 1 of each.
     *
     * @param cells the cells
     * @return the episodes, sorted by cell then episode, without repeated cells
     */
    public List<PlannedEpisode> episodes(Collection<Cell> cells) {
        List<PlannedEpisode> all = new ArrayList<>();
        for (Cell cell : cells.stream().distinct().sorted().toList()) {
            long h = cell.seedHash();
            for (int e = 0; e < episodes; e++) {
                all.add(new PlannedEpisode(new EpisodeKey(cell, e), SeededRandom.derive(baseSeed, h, e)));
            }
        }
        return List.copyOf(all);
    }
}
