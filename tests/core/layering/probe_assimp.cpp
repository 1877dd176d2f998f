#include <assimp/Importer.hpp>
