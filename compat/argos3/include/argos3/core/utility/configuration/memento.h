#pragma once
// ARGoS3's memento: saving and restoring an object's state in a byte array.
#include <argos3/core/utility/datatypes/byte_array.h>

namespace argos {

class CMemento {
 public:
  virtual ~CMemento() = default;
  virtual void SaveState(CByteArray& c_buffer) = 0;
  virtual void LoadState(CByteArray& c_buffer) = 0;
};

}  // namespace argos
