package io.github.cnl.experiment;

import java.util.List;
import java.util.Objects;

/**
 * What a sweep runs: a grid, a seed plan and the part of it this process takes.
 *
 * @param grid the parameter grid
 * @param seeds episodes per cell and the base seed
 * @param shard the part to run, {@link ShardSpec#WHOLE} for all
 */
public record SweepSpec(ParameterGrid grid, SeedPlan seeds, ShardSpec shard) {

    /**
     * Checks that nothing is missing.
     *
     * @param grid the parameter grid
     * @param seeds episodes per cell and the base seed
     * @param shard the part to run, {@link ShardSpec#WHOLE} for all
     */
    public SweepSpec {
        Objects.requireNonNull(grid, "grid");
        Objects.requireNonNull(seeds, "seeds");
        Objects.requireNonNull(shard, "shard");
    }

    /**
     * The experiences of this part, each checked by the arm package.
     *
     * @return this shard's experiences, sorted by cell then episode
     * @throws IllegalArgumentException if a cell's parameters are rejected
     */
    public List<PlannedExperience> experiences() {
        List<PlannedExperience> all = seeds.experiences(grid.cells());
        List<PlannedExperience> part = shard.select(all);
        for (PlannedExperience planned : part) {
            planned.parameters();
        }
        return part;
    }
}
