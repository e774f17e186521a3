/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

\*---------------------------------------------------------------------------*/


#include "demBridgeCalls.H"


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demEngine::demEngine(const dictionary& dict, const fileName& dictFile)
{
    const std::string tree = dictionaryToJson(dict);
    const std::string lines = dictionaryEntryLines(dict);
    engineCall("reading the scene dictionary", [&]
    {
        handle_.reset
        (
            new handle(dem::new_engine(dictFile, tree, lines))
        );
    });
}


Foam::demEngine::~demEngine()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demEngine::addWallPatch(const polyPatch& patch)
{
    addWallPatch(patch.name(), patch.localPoints(), patch.localFaces());
}


void Foam::demEngine::addWallPatch
(
    const word& name,
    const pointField& pts,
    const faceList& faces
)
{
    std::vector<int32_t> offsets(faces.size() + 1, 0);
    std::vector<int32_t> labels;
    labels.reserve(4*faces.size());
    forAll(faces, facei)
    {
        for (const label pointi : faces[facei])
        {
            labels.push_back(int32_t(pointi));
        }
        offsets[facei + 1] = int32_t(labels.size());
    }

    engineCall("handing the wall patches to the engine", [&]
    {
        handle_->engine->add_wall_patch
        (
            name,
            flat(pts),
            rust::Slice<const int32_t>(offsets.data(), offsets.size()),
            rust::Slice<const int32_t>(labels.data(), labels.size())
        );
    });
}


void Foam::demEngine::setGravity(const vector& g)
{
    const double xyz[3] = {g.x(), g.y(), g.z()};
    engineCall("setting gravity", [&]
    {
        handle_->engine->set_gravity(rust::Slice<const double>(xyz, 3));
    });
}


Foam::label Foam::demEngine::inject(const fileName& caseDir)
{
    return engineCall("creating the initial particles", [&]
    {
        return label(handle_->engine->inject(caseDir));
    });
}


void Foam::demEngine::addParticles
(
    const labelUList& ids,
    const UList<vector>& positions,
    const UList<scalar>& diameters,
    const UList<vector>& velocities,
    const UList<vector>& angularVelocities
)
{
    std::vector<int64_t> id64(ids.begin(), ids.end());
    engineCall("reading the restart cloud", [&]
    {
        handle_->engine->add_particles
        (
            rust::Slice<const int64_t>(id64.data(), id64.size()),
            flat(positions),
            rust::Slice<const double>(diameters.cdata(), size_t(diameters.size())),
            flat(velocities),
            flat(angularVelocities)
        );
    });
}


void Foam::demEngine::finalise()
{
    engineCall("checking the initial state", [&]
    {
        handle_->engine->finalise();
    });
}


void Foam::demEngine::evolve(const scalar deltaT)
{
    engineCall("advancing the DEM", [&]
    {
        handle_->engine->evolve(deltaT);
    });
}


Foam::label Foam::demEngine::removeParticles(const labelUList& ids)
{
    const engineFpEnvironment fpEnvironment;
    std::vector<int64_t> id64(ids.begin(), ids.end());
    return label
    (
        handle_->engine->remove_particles
        (
            rust::Slice<const int64_t>(id64.data(), id64.size())
        )
    );
}


Foam::label Foam::demEngine::size() const
{
    return label(handle_->engine->particle_count());
}


Foam::labelList Foam::demEngine::ids() const
{
    const rust::Slice<const int64_t> id64 = handle_->engine->ids();
    labelList result(label(id64.size()));
    forAll(result, i)
    {
        result[i] = label(id64[i]);
    }
    return result;
}


Foam::tmp<Foam::vectorField> Foam::demEngine::positions() const
{
    return toVectorField(handle_->engine->positions_m());
}


Foam::tmp<Foam::vectorField> Foam::demEngine::velocities() const
{
    return toVectorField(handle_->engine->velocities_m_per_s());
}


Foam::tmp<Foam::vectorField> Foam::demEngine::angularVelocities() const
{
    return toVectorField(handle_->engine->angular_velocities_rad_per_s());
}


Foam::tmp<Foam::scalarField> Foam::demEngine::diameters() const
{
    const rust::Vec<double> d = handle_->engine->diameters_m();
    tmp<scalarField> tfld(new scalarField(label(d.size())));
    scalarField& fld = tfld.ref();
    forAll(fld, i)
    {
        fld[i] = d[i];
    }
    return tfld;
}


std::string Foam::demEngine::origin(const label index) const
{
    return std::string(handle_->engine->particle_origin(size_t(index)));
}


Foam::List<Foam::vector> Foam::demEngine::wallForces() const
{
    const rust::Slice<const double> loads = handle_->engine->wall_patch_loads();
    List<vector> result(label(loads.size()/6));
    forAll(result, patchi)
    {
        result[patchi] =
            vector(loads[6*patchi], loads[6*patchi + 1], loads[6*patchi + 2]);
    }
    return result;
}


Foam::List<Foam::vector> Foam::demEngine::wallMoments() const
{
    const rust::Slice<const double> loads = handle_->engine->wall_patch_loads();
    List<vector> result(label(loads.size()/6));
    forAll(result, patchi)
    {
        result[patchi] =
            vector(loads[6*patchi + 3], loads[6*patchi + 4], loads[6*patchi + 5]);
    }
    return result;
}


Foam::scalar Foam::demEngine::kineticEnergy() const
{
    return handle_->engine->kinetic_energy_j();
}


Foam::scalar Foam::demEngine::timeStep() const
{
    return handle_->engine->dem_time_step_s();
}


Foam::label Foam::demEngine::stepsLastEvolve() const
{
    return label(handle_->engine->steps_last_evolve());
}


Foam::label Foam::demEngine::pairContacts() const
{
    return label(handle_->engine->pair_contacts());
}


Foam::label Foam::demEngine::wallContacts() const
{
    return label(handle_->engine->wall_contacts());
}


Foam::scalar Foam::demEngine::maxOverlapFraction() const
{
    return handle_->engine->max_overlap_fraction();
}


std::string Foam::demEngine::summary() const
{
    return std::string(handle_->engine->summary());
}


namespace
{

Foam::labelList toLabels(const rust::Vec<int64_t>& v)
{
    Foam::labelList result(Foam::label(v.size()));
    forAll(result, i)
    {
        result[i] = Foam::label(v[i]);
    }
    return result;
}

Foam::vectorField toVectors(const rust::Vec<double>& v)
{
    return toVectorField(rust::Slice<const double>(v.data(), v.size()))();
}

} // End anonymous namespace


void Foam::demEngine::pairHistory(labelList& ids, vectorField& springs) const
{
    ids = toLabels(handle_->engine->history_pair_ids());
    springs = toVectors(handle_->engine->history_pair_springs_m());
}


void Foam::demEngine::wallHistory
(
    labelList& ids,
    vectorField& normals,
    vectorField& springs
) const
{
    ids = toLabels(handle_->engine->history_wall_ids());
    normals = toVectors(handle_->engine->history_wall_normals());
    springs = toVectors(handle_->engine->history_wall_springs_m());
}


void Foam::demEngine::setContactHistory
(
    const labelUList& pairIds,
    const UList<vector>& pairSprings,
    const labelUList& wallIds,
    const UList<vector>& wallNormals,
    const UList<vector>& wallSprings,
    const bool onlyOwn
)
{
    const std::vector<int64_t> pairs64(pairIds.begin(), pairIds.end());
    const std::vector<int64_t> walls64(wallIds.begin(), wallIds.end());
    engineCall("reading the contact history of the restart", [&]
    {
        handle_->engine->set_contact_history
        (
            rust::Slice<const int64_t>(pairs64.data(), pairs64.size()),
            flat(pairSprings),
            rust::Slice<const int64_t>(walls64.data(), walls64.size()),
            flat(wallNormals),
            flat(wallSprings),
            onlyOwn
        );
    });
}


bool Foam::demEngine::gasActive() const
{
    return handle_->engine->gas_active();
}


Foam::word Foam::demEngine::gasInterpolation() const
{
    return word(std::string(handle_->engine->gas_interpolation()));
}


Foam::word Foam::demEngine::voidFractionMethod() const
{
    return word(std::string(handle_->engine->void_fraction_method()));
}


Foam::scalar Foam::demEngine::voidFractionMinimum() const
{
    return handle_->engine->void_fraction_minimum();
}


Foam::scalar Foam::demEngine::voidFractionSmoothingLength() const
{
    return handle_->engine->void_fraction_smoothing_length_m();
}


void Foam::demEngine::setGasProperties(const scalar rho, const scalar mu)
{
    engineCall("setting the gas properties", [&]
    {
        handle_->engine->set_gas_properties(rho, mu);
    });
}


void Foam::demEngine::setGasState
(
    const UList<vector>& U,
    const UList<vector>& gradP,
    const UList<scalar>& voidFraction
)
{
    engineCall("handing the gas state to the particles", [&]
    {
        handle_->engine->set_gas_state
        (
            flat(U),
            flat(gradP),
            rust::Slice<const double>
            (
                voidFraction.size() ? voidFraction.cdata() : nullptr,
                size_t(voidFraction.size())
            )
        );
    });
}


Foam::tmp<Foam::scalarField> Foam::demEngine::dragCoefficients() const
{
    const rust::Vec<double> k(handle_->engine->drag_coefficients_kg_per_s());
    tmp<scalarField> tfld(new scalarField(label(k.size())));
    forAll(tfld(), i)
    {
        tfld.ref()[i] = k[i];
    }
    return tfld;
}


Foam::tmp<Foam::vectorField> Foam::demEngine::dragImpulses() const
{
    const rust::Vec<double> j(handle_->engine->drag_impulses_n_s());
    return toVectorField(rust::Slice<const double>(j.data(), j.size()));
}


void Foam::demEngine::applyDragCorrection
(
    const UList<vector>& dU,
    const scalar dt
)
{
    engineCall("applying the implicit drag", [&]
    {
        handle_->engine->apply_drag_correction(flat(dU), dt);
    });
}


void Foam::demEngine::gasMomentum(vector& drag, vector& pressure) const
{
    const rust::Vec<double> m(handle_->engine->gas_momentum_n_s());
    drag = vector(m[0], m[1], m[2]);
    pressure = vector(m[3], m[4], m[5]);
}


Foam::vector Foam::demEngine::momentum() const
{
    const rust::Vec<double> m(handle_->engine->momentum_kg_m_per_s());
    return vector(m[0], m[1], m[2]);
}


Foam::demPassTimes Foam::demEngine::passTimes() const
{
    const dem::PassTimes t(handle_->engine->pass_times());
    demPassTimes result;
    result.neighbourLists = t.neighbour_s;
    result.pairs = t.pairs_s;
    result.walls = t.walls_s;
    result.stepTotals = t.totals_s;
    result.waiting = t.waiting_s;
    result.threads = label(t.threads);
    result.steps = label(t.steps);
    result.builds = label(t.builds);
    return result;
}


// ************************************************************************* //
