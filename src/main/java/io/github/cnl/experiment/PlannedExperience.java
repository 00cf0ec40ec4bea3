package io.github.cnl.experiment;

import io.github.cnl.tasks.arm.ExperienceParameters;
import java.util.Objects;

/**
 * One learning experience that a sweep is to run.
 *
 * @param key its cell and episode
 * @param seed its seed, derived by a {@link SeedPlan}
 */
public record PlannedExperience(ExperienceKey key, long seed) implements Comparable<PlannedExperience> {

    /**
     * Checks that the key is there.
     *
     * @param key its cell and episode
     * @param seed its seed, derived by a {@link SeedPlan}
     */
    public PlannedExperience {
        Objects.requireNonNull(key, "key");
    }

    /** @return the cell */
    public GridCell cell() {
        return key.cell();
    }

    /** @return the episode number */
    public int episode() {
        return key.episode();
    }

    /**
     * @return the parameters of the experience
     * @throws IllegalArgumentException if the arm package rejects them
     */
    public ExperienceParameters parameters() {
        return key.cell().parameters(seed);
    }

    /** By key. */
    @Override
    public int compareTo(PlannedExperience other) {
        return key.compareTo(other.key);
    }
}
